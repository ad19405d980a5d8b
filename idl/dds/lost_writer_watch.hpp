#pragma once
// Which writer of a reader's topic lost its liveliness. Fast DDS 2.9 changes no instance state a
// reader can take when a writer's liveliness lapses; it reports it in the reader's liveliness
// status, naming the writer. The counts are compared between polls, not the *_change fields,
// which the reader's listener resets. Two writers lost between two polls name only the last:
// callers also drop what stays silent.
#include <fastdds/dds/subscriber/DataReader.hpp>

#include <cstdint>
#include <optional>

namespace uavcov::wire {

class LostWriterWatch {
 public:
  // The writer whose liveliness was lost since the last call, if any.
  std::optional<eprosima::fastdds::dds::InstanceHandle_t> poll(
      eprosima::fastdds::dds::DataReader& reader) {
    eprosima::fastdds::dds::LivelinessChangedStatus status;
    reader.get_liveliness_changed_status(status);
    const bool lost = status.not_alive_count > dead_ || status.alive_count < alive_;
    alive_ = status.alive_count;
    dead_ = status.not_alive_count;
    if (!lost) return std::nullopt;
    return status.last_publication_handle;
  }

 private:
  std::int32_t alive_ = 0;
  std::int32_t dead_ = 0;
};

}  // namespace uavcov::wire
