#include "common/dds/profiles.h"

#include <cstdlib>
#include <fstream>
#include <string>
#include <system_error>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "common/util/config_error.h"

namespace mact::common::dds {

std::filesystem::path default_profiles_path(const std::filesystem::path& root_dir) {
  const char* from_env = std::getenv(std::string(kProfilesEnvVar).c_str());
  if (from_env != nullptr && from_env[0] != '\0') {
    return std::filesystem::path(from_env);
  }
  return root_dir / std::filesystem::path(kDefaultProfilesRelativePath);
}

void load_profiles(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw ConfigError("DDS profiles file '" + name + "': not found or not a regular file");
  }
  if (!std::ifstream(path).good()) {
    throw ConfigError("DDS profiles file '" + name + "': cannot be read");
  }
  auto* factory = eprosima::fastdds::dds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(name) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    throw ConfigError("DDS profiles file '" + name +
                      "': Fast DDS refused it (malformed XML or unknown element; see its log)");
  }
}

}  // namespace mact::common::dds
