# `cmake --install build --prefix P`: what code on a robot links (a ROS 2 node, a motor-control
# loop): the controller and the files it loads (serl::control, serl::controller_io: a policy or
# gains file and a robot file into a serl::Controller), and below them the kinematic model, the
# analytic controller and the networks (serl::base, serl::kinematics, serl::agents), their headers
# and a CMake package, so that another project's find_package(serl) and
# target_link_libraries(app serl::controller_io) work. Training, ODE, Ceres and NLopt stay out.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS serl_eigen_abi serl_base serl_kinematics serl_agents serl_control
                serl_controller_io serl_build_options
        EXPORT serlTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/kinematics/base/include/
                  ${PROJECT_SOURCE_DIR}/kinematics/include/
                  ${PROJECT_SOURCE_DIR}/agents/include/
                  ${PROJECT_SOURCE_DIR}/control/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# Of apps/io, only the headers of serl::controller_io.
foreach(header atomic_file config_error yaml_reader yaml_config robot_file gains_file
               controller_file)
  install(FILES ${PROJECT_SOURCE_DIR}/apps/io/include/serl/io/${header}.h
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/serl/io)
endforeach()
install(EXPORT serlTargets NAMESPACE serl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/serl)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/serlConfig.cmake.in
  ${PROJECT_BINARY_DIR}/serlConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/serl)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/serlConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/serlConfig.cmake ${PROJECT_BINARY_DIR}/serlConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/serl)
