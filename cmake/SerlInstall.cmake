# `cmake --install build --prefix P`: what code on a robot links (a ROS 2 node, a motor-control
# loop): the kinematic model, the analytic controller, policy files and their inference
# (serl::base, serl::kinematics, serl::agents), their headers and a CMake package, so that
# another project's find_package(serl) and target_link_libraries(app serl::agents) work.
# Training, ODE, Ceres and NLopt stay out.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS serl_eigen_abi serl_base serl_kinematics serl_agents serl_build_options
        EXPORT serlTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/kinematics/base/include/
                  ${PROJECT_SOURCE_DIR}/kinematics/include/
                  ${PROJECT_SOURCE_DIR}/agents/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT serlTargets NAMESPACE serl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/serl)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/serlConfig.cmake.in
  ${PROJECT_BINARY_DIR}/serlConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/serl)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/serlConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/serlConfig.cmake ${PROJECT_BINARY_DIR}/serlConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/serl)
