// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/atomic_file.h"

#include <filesystem>

#include "colmap/util/logging.h"

namespace colmap {
namespace mvs {
namespace dvp {

void WriteAtomically(const std::string& path,
                     const std::function<bool(const std::string&)>& write) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code error;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), error);
    THROW_CHECK(!error) << "Cannot create the folder of " << path << ": "
                        << error.message();
  }
  const std::string tmp_path = path + ".tmp";
  bool ok = false;
  try {
    ok = write(tmp_path);
  } catch (...) {
    fs::remove(tmp_path, error);
    throw;
  }
  if (ok) {
    fs::rename(tmp_path, target, error);
    ok = !error;
  }
  if (!ok) {
    fs::remove(tmp_path, error);
    THROW_CHECK(false) << "Cannot write " << path
                       << ": check that the folder is writable and the disk "
                          "is not full.";
  }
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
