#include "atomic_file.h"

#include "colmap/sensor/bitmap.h"
#include "colmap/util/logging.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace colmap {
namespace dvp_eval {
namespace {

void RenameOver(const std::string& tmp_path, const std::string& path) {
  std::error_code error;
  std::filesystem::rename(tmp_path, path, error);
  if (error) {
    std::filesystem::remove(tmp_path, error);
    LOG(FATAL_THROW) << path << ": cannot move " << tmp_path
                     << " into place; check that the folder is writable.";
  }
}

}  // namespace

void WriteFileAtomically(const std::string& path,
                         const std::string& contents) {
  const std::string tmp_path = path + ".tmp";
  {
    std::ofstream file(tmp_path, std::ios::binary | std::ios::trunc);
    THROW_CHECK(file.is_open())
        << tmp_path << ": cannot create the file; check that the folder "
        << "exists and is writable.";
    file.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    file.close();
    THROW_CHECK(!file.fail())
        << tmp_path << ": write failed; check free disk space.";
  }
  RenameOver(tmp_path, path);
}

void WritePngAtomically(const std::string& path, const Bitmap& bitmap) {
  // The .tmp suffix is no image format FreeImage knows, so Bitmap::Write
  // falls back to PNG.
  const std::string tmp_path = path + ".tmp";
  THROW_CHECK(bitmap.Write(tmp_path))
      << tmp_path << ": cannot write the PNG; check that the folder exists "
      << "and is writable.";
  RenameOver(tmp_path, path);
}

}  // namespace dvp_eval
}  // namespace colmap
