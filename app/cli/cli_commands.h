// The command-line subcommands of quadlayout (each returns the process exit code).
#pragma once
#include <string>
#include <vector>

namespace ql {

int runSolve(const std::vector<std::string>& args);  // quadlayout solve MESH [options]
int runTable(const std::vector<std::string>& args);  // quadlayout table MESH... [options]
void printSolveHelp();
void printTableHelp();

} // namespace ql
