// lmp as a user runs it, under mpirun with the DSPH plugin loaded by the script; shared by
// the lmp tests.
#pragma once

#include <cstdlib>
#include <fstream>
#include <string>

#include "test_files.h"

namespace dsph_test {

struct RunResult {
  int status;
  std::string output;  // screen and log
};

inline RunResult run_lmp(int ranks, const std::string& dir, const std::string& name, const std::string& script)
{
  const std::string input = dir + "/in." + name;
  const std::string log = dir + "/log." + name;
  const std::string screen = dir + "/screen." + name;
  std::ofstream(input) << "plugin load " << DSPH_PLUGIN_SO << "\n" << script;
  const std::string command = std::string(DSPH_MPIEXEC) + " -np " + std::to_string(ranks) +
                              " --allow-run-as-root --oversubscribe " + DSPH_LMP_EXE + " -nocite -in " +
                              shell_quote(input) + " -log " + shell_quote(log) + " > " + shell_quote(screen) + " 2>&1";
  const int status = std::system(command.c_str());
  return {status, read_text(screen) + read_text(log)};
}

}  // namespace dsph_test
