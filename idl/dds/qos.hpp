#pragma once
// The QoS of every topic (DESIGN.md "Topics"), in one place. Lockstep writers keep all samples
// in bounded histories, so that a slow reader (the monitor) throttles the world instead of
// losing ticks; real-time topics keep the last few (late data is just late).
#include "bus.hpp"

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace uavcov::wire {

struct QosSizing {
  std::int32_t uavs = 64;     // instances of the keyed UAV topics
  std::int32_t targets = 64;  // instances of the keyed target topic
};

eprosima::fastdds::dds::DataWriterQos mission_writer_qos();
eprosima::fastdds::dds::DataReaderQos mission_reader_qos();
eprosima::fastdds::dds::DataWriterQos terrain_writer_qos();
eprosima::fastdds::dds::DataReaderQos terrain_reader_qos();
eprosima::fastdds::dds::DataWriterQos clock_writer_qos(TimeMode mode);
eprosima::fastdds::dds::DataReaderQos clock_reader_qos(TimeMode mode);
eprosima::fastdds::dds::DataWriterQos state_writer_qos(TimeMode mode);
eprosima::fastdds::dds::DataReaderQos state_reader_qos(TimeMode mode, const QosSizing& s);
// Real time only: the monitor counts every state the UAVs publish.
eprosima::fastdds::dds::DataReaderQos monitor_state_reader_qos(const QosSizing& s);
eprosima::fastdds::dds::DataWriterQos belief_writer_qos();
eprosima::fastdds::dds::DataReaderQos belief_reader_qos(const QosSizing& s);
eprosima::fastdds::dds::DataWriterQos truth_writer_qos(TimeMode mode);
eprosima::fastdds::dds::DataReaderQos truth_reader_qos(TimeMode mode);

}  // namespace uavcov::wire
