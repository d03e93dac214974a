// Whole-or-nothing text outputs: the text goes to PATH.tmp beside the target, is flushed, and is
// renamed over PATH only when complete, so a crash or a full disk never leaves half a file (and
// never destroys the previous one).
#pragma once

#include <string>
#include <utility>

namespace hmloco::app {

// Throws std::runtime_error naming the file and the OS reason.
void WriteTextAtomically(const std::string& path, const std::string& text);

// For writers that fill a file themselves (HDF5 datasets, videos): the temporary beside `path`
// to write instead (PATH.tmp), and the rename over `path` once it is complete (throws naming
// both files and the OS reason, and removes the temporary).
std::string TemporaryPathFor(const std::string& path);
void CommitTemporary(const std::string& tmp, const std::string& path);

// The temporary of an output that a writer fills over time (a dataset): removed when the scope
// ends without Commit(), so an error (a full disk, a bad config) leaves no PATH.tmp behind and
// PATH as it was. A kill leaves the temporary, which its format marks incomplete.
class PendingFile {
 public:
  explicit PendingFile(std::string path);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;
  const std::string& tmp() const { return tmp_; }
  void Commit();  // CommitTemporary(tmp, path)

 private:
  std::string path_, tmp_;
  bool committed_ = false;
};

// Copies `from` to `to` through to's temporary (a kill mid-copy leaves `to` as it was).
void CopyFileAtomically(const std::string& from, const std::string& to);

}  // namespace hmloco::app
