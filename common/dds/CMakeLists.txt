# common/dds: Fast DDS helpers (profiles, participant, typed endpoints, topic
# names). Does not depend on the generated IDL code: the typed Writer/Reader in
# endpoint.h are templates over a generated PubSubType.
add_library(mact_dds
  participant.cpp
  profiles.cpp
  topics.cpp
)
add_library(mact::dds ALIAS mact_dds)
target_include_directories(mact_dds PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mact_dds PUBLIC fastrtps fastcdr mact::util PRIVATE mact_warnings)

# The process adapters' shared part: conversions between the generated IDL
# types and the core structs (messages.h) and the `service:` block of
# training configs (service_config.h). Only DDS adapters link it.
add_library(mact_dds_messages
  messages.cpp
  service_config.cpp
)
add_library(mact::dds_messages ALIAS mact_dds_messages)
target_link_libraries(mact_dds_messages PUBLIC mact::dds mact::idl mact::replay mact::nn mact::util
  PRIVATE mact_warnings)
