// The CLI's password prompt: reads a line from the controlling terminal with echo off.
// Without a terminal (a script, CI) it throws, naming the environment variable to set.
#pragma once
#include <string>

namespace cli {

std::string promptPassword(const std::string& question);

}  // namespace cli
