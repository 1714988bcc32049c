#pragma once
// The subcommands of diaphane-cli. Each takes the arguments after its name and returns the exit
// code; bad arguments throw cli::UsageError, bad data throws diaphane::Error.

#include <string>
#include <vector>

namespace diaphane::cli {

using ArgList = std::vector<std::string>;

int runRender(const ArgList& args);
int runInfo(const ArgList& args);
int runTemplates(const ArgList& args);

}  // namespace diaphane::cli
