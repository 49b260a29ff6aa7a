#pragma once
/// Fast DDS XML profiles (deploy/profiles/): participant, transport and
/// per-topic QoS. Load them with load_profiles() before making any participant.

#include <filesystem>
#include <string_view>

namespace mact::common::dds {

/// Environment variable that names the profiles file to use instead of the default.
inline constexpr std::string_view kProfilesEnvVar = "MACT_PROFILES";
/// Path of the default profiles file, relative to the repository/install root.
inline constexpr std::string_view kDefaultProfilesRelativePath = "deploy/profiles/default.xml";

/// Participant profile names present in every MACT profiles file.
inline constexpr std::string_view kParticipantProfile = "mact_participant";

/// The profiles file to use: $MACT_PROFILES when set and non-empty, else
/// <root_dir>/deploy/profiles/default.xml. Does not check that it exists.
std::filesystem::path default_profiles_path(const std::filesystem::path& root_dir = ".");

/// Loads a Fast DDS XML profiles file into the process-wide participant factory.
/// Loading the same file again is harmless. Throws ConfigError naming the file
/// when it does not exist or Fast DDS refuses it.
void load_profiles(const std::filesystem::path& path);

}  // namespace mact::common::dds
