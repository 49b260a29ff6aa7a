// Every ROS 2 message in idl/msg/<Name>.msg lists the members of struct <Name>
// in idl/*.idl, in order, with the ROS 2 type of each IDL type, so that ROS 2
// tools built from the .msg files read what MACT writes (XCDR1 @final: the
// wire is the member types in order). Both files are parsed here, simply:
// one member per ';' in IDL, one field per line in .msg.

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

const std::filesystem::path kIdlDir = std::filesystem::path(MACT_SOURCE_DIR) / "idl";
const std::filesystem::path kMsgDir = kIdlDir / "msg";

struct Field {
  std::string type;  // ROS 2 .msg type
  std::string name;
  bool operator==(const Field&) const = default;
};

std::ostream& operator<<(std::ostream& out, const Field& field) {
  return out << field.type << " " << field.name;
}

// A parsed IDL struct: its members with their types mapped to ROS 2 types.
struct IdlStruct {
  std::vector<Field> fields;
  bool keyed = false;                // has a @key member (ROS 2 messages have none)
  std::vector<std::string> errors;  // members whose type has no ROS 2 equivalent
};

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string strip_idl_comments(const std::string& text) {
  return std::regex_replace(std::regex_replace(text, std::regex(R"(//[^\n]*)"), ""),
                            std::regex(R"(/\*[\s\S]*?\*/)"), "");
}

// IDL type -> ROS 2 .msg type (rosidl's mapping, the types MACT uses).
std::optional<std::string> ros2_type(const std::string& idl_type) {
  static const std::map<std::string, std::string> kScalars = {
      {"boolean", "bool"},   {"octet", "uint8"},     {"uint8", "uint8"},   {"int8", "int8"},
      {"int16", "int16"},    {"uint16", "uint16"},   {"int32", "int32"},   {"uint32", "uint32"},
      {"int64", "int64"},    {"uint64", "uint64"},   {"float", "float32"}, {"double", "float64"},
      {"string", "string"}};
  if (const auto found = kScalars.find(idl_type); found != kScalars.end()) {
    return found->second;
  }
  static const std::regex kSequence(R"(sequence<(\w+)>)");
  std::smatch match;
  if (std::regex_match(idl_type, match, kSequence)) {
    if (const auto found = kScalars.find(match[1].str()); found != kScalars.end()) {
      return found->second + "[]";
    }
    // A sequence of another message of the package (IDL struct names are
    // CamelCase, as ROS 2 message names): "TransitionChunk[]".
    if (std::isupper(static_cast<unsigned char>(match[1].str().front()))) {
      return match[1].str() + "[]";
    }
  }
  return std::nullopt;
}

// The members of `struct name { ... };` in IDL text (nullopt: no such struct).
std::optional<IdlStruct> parse_idl_struct(const std::string& idl_text, const std::string& name) {
  const std::string text = strip_idl_comments(idl_text);
  const std::regex start("struct\\s+" + name + "\\s*\\{");
  std::smatch match;
  if (!std::regex_search(text, match, start)) {
    return std::nullopt;
  }
  const std::size_t body_begin = static_cast<std::size_t>(match.position(0) + match.length(0));
  const std::size_t body_end = text.find('}', body_begin);
  if (body_end == std::string::npos) {
    return std::nullopt;
  }
  IdlStruct result;
  std::istringstream members(text.substr(body_begin, body_end - body_begin));
  std::string member;
  static const std::regex kAnnotation(R"(@\w+(\([^)]*\))?)");
  static const std::regex kMember(R"(^\s*(sequence\s*<\s*\w+\s*>|[\w:]+)\s+(\w+)\s*$)");
  while (std::getline(members, member, ';')) {
    if (std::regex_search(member, std::regex(R"(@key\b)"))) {
      result.keyed = true;
    }
    member = std::regex_replace(member, kAnnotation, "");
    if (std::all_of(member.begin(), member.end(), [](unsigned char c) { return std::isspace(c); })) {
      continue;
    }
    std::smatch parts;
    if (!std::regex_match(member, parts, kMember)) {
      result.errors.push_back("cannot parse member '" + member + "'");
      continue;
    }
    const std::string idl_type = std::regex_replace(parts[1].str(), std::regex(R"(\s+)"), "");
    const auto mapped = ros2_type(idl_type);
    if (!mapped) {
      result.errors.push_back("member " + parts[2].str() + ": IDL type '" + idl_type +
                              "' has no ROS 2 .msg equivalent here");
      continue;
    }
    result.fields.push_back({*mapped, parts[2].str()});
  }
  return result;
}

// The fields of a .msg file; lines that are not "type name" (constants,
// defaults, garbage) are reported in `errors`.
std::vector<Field> parse_msg(const std::string& msg_text, std::vector<std::string>& errors) {
  std::vector<Field> fields;
  std::istringstream lines(msg_text);
  std::string line;
  static const std::regex kField(R"(^\s*([a-z][a-z0-9]*(\[\])?|[A-Z][A-Za-z0-9]*(\[\])?)\s+([a-z][a-z0-9_]*)\s*$)");
  while (std::getline(lines, line)) {
    line = line.substr(0, line.find('#'));
    if (std::all_of(line.begin(), line.end(), [](unsigned char c) { return std::isspace(c); })) {
      continue;
    }
    std::smatch parts;
    if (!std::regex_match(line, parts, kField)) {
      errors.push_back("not a plain 'type name' field: '" + line + "'");
      continue;
    }
    fields.push_back({parts[1].str(), parts[4].str()});
  }
  return fields;
}

// Finds struct `name` in the idl/*.idl files.
std::optional<IdlStruct> find_idl_struct(const std::string& name, std::string& found_in) {
  for (const auto& entry : std::filesystem::directory_iterator(kIdlDir)) {
    if (entry.path().extension() != ".idl") {
      continue;
    }
    if (auto parsed = parse_idl_struct(read_text(entry.path()), name)) {
      found_in = entry.path().filename().string();
      return parsed;
    }
  }
  return std::nullopt;
}

TEST(MsgMatchesIdl, TheMonitoringMessagesAreShipped) {
  for (const char* name : {"Episode", "LearnerStats", "ActorStats"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(kMsgDir / (std::string(name) + ".msg"))) << name;
  }
}

TEST(MsgMatchesIdl, EveryMsgFileListsItsIdlStructInOrder) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kMsgDir)) {
    if (entry.path().extension() != ".msg") {
      continue;
    }
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(entry.path().filename().string());
    std::string idl_file;
    const auto idl = find_idl_struct(name, idl_file);
    ASSERT_TRUE(idl.has_value()) << "no struct " << name << " in " << kIdlDir;
    EXPECT_TRUE(idl->errors.empty()) << idl_file << ": " << idl->errors.front();
    EXPECT_FALSE(idl->keyed) << idl_file << ": struct " << name
                             << " has a @key; ROS 2 messages are keyless, so ROS 2 readers "
                                "would not match its writers: ship no .msg for it";
    std::vector<std::string> msg_errors;
    const auto msg = parse_msg(read_text(entry.path()), msg_errors);
    EXPECT_TRUE(msg_errors.empty()) << msg_errors.front();
    EXPECT_EQ(msg, idl->fields) << "differs from struct " << name << " in " << idl_file;
    // Name the first difference, for a readable failure.
    for (std::size_t i = 0; i < std::min(msg.size(), idl->fields.size()); ++i) {
      if (!(msg[i] == idl->fields[i])) {
        ADD_FAILURE() << "field " << i << ": .msg has '" << msg[i] << "', " << idl_file
                      << " has '" << idl->fields[i] << "'";
        break;
      }
    }
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

// The parsers themselves: a drifted pair is caught.
TEST(MsgMatchesIdl, ParsersSeeOrderTypeAndNameDifferences) {
  const std::string idl =
      "module m { module msg { @final struct S {\n"
      "  uint32 a;   // first\n"
      "  sequence<float> b;\n"
      "  /* block */ double c;\n"
      "  boolean d; sequence< octet > e;\n"
      "}; }; };\n";
  const auto parsed = parse_idl_struct(idl, "S");
  ASSERT_TRUE(parsed.has_value());
  EXPECT_TRUE(parsed->errors.empty());
  EXPECT_FALSE(parsed->keyed);
  const std::vector<Field> expected = {
      {"uint32", "a"}, {"float32[]", "b"}, {"float64", "c"}, {"bool", "d"}, {"uint8[]", "e"}};
  EXPECT_EQ(parsed->fields, expected);

  std::vector<std::string> errors;
  EXPECT_EQ(parse_msg("# c\nuint32 a\nfloat32[] b  # x\nfloat64 c\nbool d\nuint8[] e\n", errors),
            expected);
  EXPECT_TRUE(errors.empty());
  EXPECT_NE(parse_msg("float32[] b\nuint32 a\nfloat64 c\nbool d\nuint8[] e\n", errors), expected);
  EXPECT_NE(parse_msg("uint32 a\nfloat64[] b\nfloat64 c\nbool d\nuint8[] e\n", errors), expected);
  EXPECT_NE(parse_msg("uint32 a\nfloat32[] bb\nfloat64 c\nbool d\nuint8[] e\n", errors), expected);
  EXPECT_TRUE(errors.empty());
  parse_msg("uint32 A=1\nuint32 a 5\n", errors);
  EXPECT_EQ(errors.size(), 2u);

  const auto keyed = parse_idl_struct("struct K { @key uint32 id; double x; };", "K");
  ASSERT_TRUE(keyed.has_value());
  EXPECT_TRUE(keyed->keyed);
  const auto nested = parse_idl_struct("struct N { geometry_msgs::msg::dds_::Pose_ pose; };", "N");
  ASSERT_TRUE(nested.has_value());
  EXPECT_EQ(nested->errors.size(), 1u);
  EXPECT_FALSE(parse_idl_struct(idl, "Missing").has_value());

  // A sequence of another message of the package (TransitionBatch's chunks).
  const auto batch = parse_idl_struct("struct B { sequence<TransitionChunk> chunks; };", "B");
  ASSERT_TRUE(batch.has_value());
  EXPECT_TRUE(batch->errors.empty());
  const std::vector<Field> batch_fields = {{"TransitionChunk[]", "chunks"}};
  EXPECT_EQ(batch->fields, batch_fields);
  EXPECT_EQ(parse_msg("TransitionChunk[] chunks  # x\n", errors), batch_fields);
  EXPECT_NE(parse_msg("TransitionChunk chunks\n", errors), batch_fields);
}

}  // namespace
