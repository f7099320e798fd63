// A third-party reader run first in a child process, for the readers of
// outside files that can crash or hang on malformed input where this
// process cannot catch it: Assimp (an abort on a 138-byte OFF file, a hang
// on a PLY file, found by mesh_file_fuzz) and urdfdom's XML parser, TinyXML
// 2.6.2 (a heap over-read, found by a urdf_fuzz campaign). Only a file the
// child read to the end is then read in this process. Configuration time
// only: a fork and a second read per file. Where fork fails, nothing is
// checked and the caller reads unguarded.
#pragma once

#include <functional>
#include <string>

namespace planner::models {

// Runs read() in a child process with a time limit. read() returns whether
// the reader accepted the file (false: its own error, which the caller's
// read will report). Throws std::runtime_error ("PATH: cannot read WHAT:
// the reader (READER) crashed on it (signal N) ...") when the child crashed
// (a signal or an unexpected exit status) or did not finish within limit_ms.
void read_in_child_first(const std::string& path, const std::string& what,
                         const std::string& reader, const std::function<bool()>& read,
                         int limit_ms = 20'000);

}  // namespace planner::models
