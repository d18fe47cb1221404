#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace sceam::testing {

// The one way tests reach ../shared (real data and the reference's anchors).
inline std::string SharedPath(const std::string& relative) {
  return std::string(SCEAM_SHARED_DIR) + "/" + relative;
}

inline std::string ReadSharedFile(const std::string& relative) {
  std::ifstream file(SharedPath(relative), std::ios::binary);
  std::ostringstream contents;
  contents << file.rdbuf();
  return contents.str();
}

}  // namespace sceam::testing
