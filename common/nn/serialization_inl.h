#pragma once
// Template part of common/nn/serialization.h.

#include <cstdio>
#include <fstream>

#include "common/util/config_error.h"

namespace mact::common {

template <typename WriteFn>
void write_file_atomically(const std::string& path, WriteFn&& write) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw ConfigError(path + ": cannot open '" + temporary + "' for writing");
    BinaryWriter writer(out);
    write(writer);
    out.flush();
    if (!out) throw ConfigError(path + ": write failed");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw ConfigError(path + ": cannot rename '" + temporary + "' into place");
  }
}

}  // namespace mact::common
