// One LAMMPS instance through the library interface (one rank, in process) with the DSPH
// plugin loaded; shared by the library tests.
#pragma once

#include <string>

#include "library.h"

namespace dsph_test {

class LammpsSession {
 public:
  LammpsSession()
  {
    const char* args[] = {"dsph-test", "-log", "none", "-screen", "none", "-nocite"};
    handle_ = lammps_open_no_mpi(6, const_cast<char**>(args), nullptr);
    command(std::string("plugin load ") + DSPH_PLUGIN_SO);
  }
  ~LammpsSession() { lammps_close(handle_); }
  LammpsSession(const LammpsSession&) = delete;
  LammpsSession& operator=(const LammpsSession&) = delete;

  // Runs the commands; returns LAMMPS's error message, empty when there was none.
  std::string command(const std::string& text)
  {
    lammps_commands_string(handle_, text.c_str());
    if (!lammps_has_error(handle_)) return "";
    char buffer[2048];
    lammps_get_last_error_message(handle_, buffer, sizeof buffer);
    return buffer;
  }
  void* handle() { return handle_; }

 private:
  void* handle_;
};

}  // namespace dsph_test
