// Output files checked before any work: never an input, never each other, always writable.
#pragma once
#include <string>
#include <vector>

namespace penumbra::app {

struct OutputFile {
  std::string flag;  // "--out", "--stats", "the preview": named in the message
  std::string path;
};

// Throws InputError "<path>: <flag> <problem>" when an output is a folder, its folder is
// missing or not writable, or it is the same file as an input or another output (compared
// by inode where both exist, else by their canonical paths).
void checkOutputFiles(const std::vector<OutputFile>& outputs, const std::vector<std::string>& inputs);

}  // namespace penumbra::app
