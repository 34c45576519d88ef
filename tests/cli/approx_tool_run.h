// Runs a program of this build as a user does (through the shell) and captures its exit
// status, stdout and stderr; reads dsph-approx's OUT.csv.  Shared by the CLI tests.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "test_files.h"

namespace dsph_test {

struct ToolRun {
  int status = -1;  // exit status, -1 when the tool did not exit normally
  std::string out;
  std::string err;
};

inline ToolRun run_tool(const std::string& program, const std::vector<std::string>& args,
                        const std::filesystem::path& dir)
{
  const std::filesystem::path out_path = dir / "stdout.txt";
  const std::filesystem::path err_path = dir / "stderr.txt";
  std::string command = shell_quote(program);
  for (const std::string& arg : args) command += " " + shell_quote(arg);
  command += " >" + shell_quote(out_path.string()) + " 2>" + shell_quote(err_path.string());
  const int raw = std::system(command.c_str());
  ToolRun run;
  run.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  run.out = read_text(out_path);
  run.err = read_text(err_path);
  std::filesystem::remove(out_path);
  std::filesystem::remove(err_path);
  return run;
}

inline ToolRun run_approx_tool(const std::vector<std::string>& args, const std::filesystem::path& dir)
{
  return run_tool(DSPH_APPROX_EXE, args, dir);
}

// OUT.csv as rows of numbers: id, interface, fallback, f, gx, gy, gz.
inline std::vector<std::vector<double>> read_approx_output(const std::filesystem::path& path)
{
  std::vector<std::vector<double>> rows;
  const std::vector<std::string> lines = split(read_text(path), '\n');
  for (std::size_t k = 1; k < lines.size(); ++k) {
    std::vector<double> row;
    for (const std::string& field : split(lines[k], ',')) row.push_back(std::strtod(field.c_str(), nullptr));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace dsph_test
