#pragma once
// Creating the folder an output goes to, with an error that names it. Programs that map the failure to an
// error of their own (a command's reply, an exit code) call std::filesystem directly instead.
#include <filesystem>

namespace thermolio::util {

// Creates `dir` and its missing parents; returns it. Throws std::runtime_error "DIR: cannot create the
// folder: REASON".
std::filesystem::path create_folder(const std::filesystem::path& dir);

// The same for the folder `file` will be written to; nothing to do when the path names no folder.
void create_parent_folder(const std::filesystem::path& file);

}  // namespace thermolio::util
