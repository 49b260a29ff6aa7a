#pragma once
/// What the operator's one-shot tools (mact_estop, mact_promote) do with their
/// one sample: write it and make sure the gateways have it before exiting.
/// DDS edge only: include from a program's main, never from a core header.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <thread>

#include "common/dds/endpoint.h"
#include "common/dds/messages.h"

namespace mact::gateway {

struct Delivery {
  std::size_t readers = 0;    ///< readers matched when the wait ended
  bool acknowledged = false;  ///< every one of them acknowledged the sample
  bool ok() const { return readers > 0 && acknowledged; }
};

/// Waits up to `timeout` for a reader to match, stamps and writes `sample`,
/// then waits up to `timeout` for every matched reader to acknowledge it.
template <typename PubSubType>
Delivery deliver(common::dds::Writer<PubSubType>& writer, typename PubSubType::type& sample,
                 std::chrono::nanoseconds timeout) {
  writer.wait_for_readers(1, timeout);
  sample.stamp_ns(common::dds::now_ns());
  writer.write(sample);
  Delivery d;
  d.acknowledged = writer.wait_for_acknowledgments(timeout);
  d.readers = writer.matched_readers();
  return d;
}

/// --hold: keeps the process (and so its transient-local sample) alive until `stop`.
inline void hold_until(const std::atomic<bool>& stop) {
  while (!stop.load()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
}

}  // namespace mact::gateway
