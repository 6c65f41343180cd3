#pragma once

#include <exception>
#include <iostream>
#include <new>

#include "serl/io/config_error.h"

namespace serl {

template <typename Body>
int RunGuarded(const std::string& command, Body&& body) {
  try {
    return body();
  } catch (const boost::program_options::error& e) {
    std::cerr << "serl " << command << ": " << e.what() << " (see serl " << command << " --help)\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "serl " << command
              << ": out of memory (std::bad_alloc): an option or input file asks for more than "
                 "this machine has\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "serl " << command << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace serl
