// uavcov-cyclone: a participant of another DDS vendor (Eclipse Cyclone DDS, Debian's
// cyclonedds-dev, its types made by Cyclone's idlc from idl/uavcov.idl) on a uavcov team's bus,
// with the QoS docs/interop.md says a foreign participant must match.
//   uavcov-cyclone read --out states.csv   records every UAV state of a running mission
//   uavcov-cyclone uav --id 2              flies UAV 2 of the roster: answers every lockstep
//                                          clock with its state of the next tick, on a circle
// Both end when the mission's last clock comes (exit 0) or after --seconds (exit 1).
#include "topics.hpp"
#include "uavcov.h"  // Cyclone's idlc, in the build tree

#include <dds/dds.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace {

using uavcov::wire::Naming;
namespace topics = uavcov::wire::topics;

struct Options {
  std::string mode;  // read or uav
  int domain = uavcov::wire::kDefaultDomain;
  Naming naming = Naming::uavcov;
  double seconds = 120;
  std::string out;   // read: the CSV of states
  int id = 0;        // uav: the roster id to fly
  double speed = 0.5;   // uav: m/s, on a circle of
  double radius = 5.0;  // this many metres, turning left from the roster's start pose
  bool xcdr2 = false;   // write XCDR2 instead of XCDR1 (docs/interop.md: refused)
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "uavcov-cyclone: " << why << "\n"
            << "usage: uavcov-cyclone read --out FILE | uav --id N [--speed MPS] [--radius M] "
               "[--xcdr2]\n"
               "       [--domain N] [--ros2-names] [--seconds S]\n";
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  if (argc < 2) usage("no mode");
  o.mode = argv[1];
  if (o.mode != "read" && o.mode != "uav") usage("unknown mode '" + o.mode + "'");
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--domain") {
      o.domain = std::stoi(value());
    } else if (a == "--ros2-names") {
      o.naming = Naming::ros2;
    } else if (a == "--seconds") {
      o.seconds = std::stod(value());
    } else if (a == "--out") {
      o.out = value();
    } else if (a == "--id") {
      o.id = std::stoi(value());
    } else if (a == "--speed") {
      o.speed = std::stod(value());
    } else if (a == "--radius") {
      o.radius = std::stod(value());
    } else if (a == "--xcdr2") {
      o.xcdr2 = true;
    } else {
      usage("unknown option '" + a + "'");
    }
  }
  if (o.mode == "read" && o.out.empty()) usage("read needs --out");
  if (o.mode == "uav" && o.id <= 0) usage("uav needs --id N");
  return o;
}

void check(dds_return_t rc, const char* what) {
  if (rc < 0) {
    std::cerr << "uavcov-cyclone: " << what << ": " << dds_strretcode(rc) << "\n";
    std::exit(1);
  }
}

dds_entity_t entity(dds_entity_t e, const char* what) {
  check(e, what);
  return e;
}

// A topic of topics.hpp under the naming's topic and type names: the descriptor idlc made,
// renamed (the layout is the same; only the name announced in discovery changes).
dds_entity_t make_topic(dds_entity_t participant, const dds_topic_descriptor_t& generated,
                        const char* topic, Naming naming) {
  static std::vector<std::unique_ptr<dds_topic_descriptor_t>> descriptors;
  static std::vector<std::unique_ptr<std::string>> names;
  names.push_back(std::make_unique<std::string>(
      uavcov::wire::dds_type_name(generated.m_typename, naming)));
  descriptors.push_back(std::make_unique<dds_topic_descriptor_t>(generated));
  descriptors.back()->m_typename = names.back()->c_str();
  const std::string name = uavcov::wire::dds_topic_name(topic, naming);
  return entity(dds_create_topic(participant, descriptors.back().get(), name.c_str(), nullptr,
                                 nullptr),
                "create topic");
}

// docs/interop.md: every uavcov topic is reliable and transient-local, and its samples XCDR1.
dds_qos_t* base_qos(bool xcdr2 = false) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(5));
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_data_representation_id_t representation =
      xcdr2 ? DDS_DATA_REPRESENTATION_XCDR2 : DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(q, 1, &representation);
  return q;
}

// Takes every sample of `reader` and hands the valid ones to `f`.
template <typename Sample, typename F>
void take_all(dds_entity_t reader, F&& f) {
  constexpr std::size_t kBatch = 64;
  void* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  for (;;) {
    const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
    check(n, "take");
    for (dds_return_t i = 0; i < n; ++i) {
      if (infos[i].valid_data) f(*static_cast<const Sample*>(samples[i]));
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    if (n < static_cast<dds_return_t>(kBatch)) return;
  }
}

struct Bus {
  explicit Bus(const Options& o) {
    participant = entity(dds_create_participant(o.domain, nullptr, nullptr), "create participant");
    waitset = entity(dds_create_waitset(participant), "create waitset");
    dds_qos_t* q = base_qos();
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
    mission = reader(make_topic(participant, uavcov_wire_Mission_desc, topics::kMission, o.naming), q);
    // The lockstep clock writer keeps all and waits for its reliable readers: so does this one.
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
    clock = reader(make_topic(participant, uavcov_wire_Clock_desc, topics::kClock, o.naming), q);
    state_topic = make_topic(participant, uavcov_wire_UavState_desc, topics::kUavState, o.naming);
    dds_delete_qos(q);
  }
  ~Bus() { dds_delete(participant); }

  dds_entity_t reader(dds_entity_t topic, const dds_qos_t* q) {
    const dds_entity_t r = entity(dds_create_reader(participant, topic, q, nullptr), "create reader");
    const dds_entity_t condition = entity(dds_create_readcondition(r, DDS_ANY_STATE), "condition");
    check(dds_waitset_attach(waitset, condition, r), "attach");
    return r;
  }
  void wait(double seconds) {
    check(dds_waitset_wait(waitset, nullptr, 0, static_cast<dds_duration_t>(seconds * 1e9)), "wait");
  }

  dds_entity_t participant = 0, waitset = 0, mission = 0, clock = 0, state_topic = 0;
};

double now_s() {
  return static_cast<double>(dds_time()) * 1e-9;
}

int read_states(const Options& o) {
  Bus bus(o);
  dds_qos_t* q = base_qos();
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 64);
  const dds_entity_t states = bus.reader(bus.state_topic, q);
  dds_delete_qos(q);
  std::ofstream out(o.out);
  out << "mission_id,uav,tick,time_s,x_m,y_m\n";
  out.precision(17);
  std::cout << "cyclone: ready" << std::endl;
  const double deadline = now_s() + o.seconds;
  std::string mission_id;
  long count = 0, clocks = 0;
  bool finished = false;
  std::uint32_t writers = 0;
  while (!finished && now_s() < deadline) {
    bus.wait(0.2);
    // Said so that a test starts the mission only once every UAV's writer is matched: a
    // lockstep mission is over in a second, before a loaded machine's discovery may end.
    dds_subscription_matched_status_t matched{};
    if (dds_get_subscription_matched_status(states, &matched) == DDS_RETCODE_OK &&
        matched.current_count != writers) {
      writers = matched.current_count;
      std::cout << "cyclone: " << writers << " state writers matched" << std::endl;
    }
    take_all<uavcov_wire_Mission>(bus.mission, [&](const uavcov_wire_Mission& m) {
      mission_id = m.mission_id;
      std::cout << "cyclone: mission " << mission_id << " (" << m.scenario_name << ", "
                << m.team._length << " UAVs)" << std::endl;
    });
    take_all<uavcov_wire_UavState>(states, [&](const uavcov_wire_UavState& s) {
      out << s.mission_id << ',' << s.uav_id << ',' << s.tick << ',' << s.time_s << ','
          << s.position_m.x << ',' << s.position_m.y << '\n';
      ++count;
    });
    take_all<uavcov_wire_Clock>(bus.clock, [&](const uavcov_wire_Clock& c) {
      ++clocks;
      if (c.finished && mission_id == c.mission_id) finished = true;
    });
  }
  std::cout << "cyclone: " << count << " UAV states, " << clocks << " clock samples"
            << (finished ? ", to the mission's end" : ", no end of the mission in time") << std::endl;
  return finished ? 0 : 1;
}

int fly(const Options& o) {
  Bus bus(o);
  // As uavcov's state writer (docs/interop.md): manual-by-topic liveliness with a lease of at
  // most the readers' 1 s, asserted by every write.
  dds_qos_t* q = base_qos(o.xcdr2);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 16);
  dds_qset_liveliness(q, DDS_LIVELINESS_MANUAL_BY_TOPIC, DDS_SECS(1));
  const dds_entity_t writer =
      entity(dds_create_writer(bus.participant, bus.state_topic, q, nullptr), "create writer");
  dds_delete_qos(q);
  std::cout << "cyclone: ready" << std::endl;

  const double deadline = now_s() + o.seconds;
  std::string mission_id;
  double dt = 0, h0 = 0, x0 = 0, y0 = 0, last_write = 0;
  bool finished = false;
  std::uint64_t last_tick = 0;
  long answered = 0, relayed = 0;
  const std::uint64_t session = (static_cast<std::uint64_t>(std::rand()) << 32) ^ dds_time();

  // The pose at tick k on a left turn at constant speed from the start pose.
  const auto write_state = [&](std::uint64_t tick) {
    const double omega = o.speed / o.radius;
    const double t = static_cast<double>(tick) * dt;
    const double h = h0 + omega * t;
    const double cx = x0 - o.radius * std::sin(h0), cy = y0 + o.radius * std::cos(h0);
    uavcov_wire_UavState s{};
    s.uav_id = o.id;
    s.session = session;
    s.mission_id = const_cast<char*>(mission_id.c_str());
    s.tick = tick;
    s.time_s = t;
    s.position_m = {cx + o.radius * std::sin(h), cy - o.radius * std::cos(h)};
    s.heading = {std::cos(h), std::sin(h)};
    s.speed_mps = o.speed;
    s.turn_rate_radps = omega;
    s.mode = 0;  // idle: no pursuit target
    check(dds_write(writer, &s), "write");
    last_write = now_s();
  };

  while (!finished && now_s() < deadline) {
    bus.wait(0.1);
    take_all<uavcov_wire_Mission>(bus.mission, [&](const uavcov_wire_Mission& m) {
      if (mission_id == m.mission_id) return;
      for (std::uint32_t i = 0; i < m.team._length; ++i) {
        const uavcov_wire_UavBrief& b = m.team._buffer[i];
        if (b.id != o.id) continue;
        mission_id = m.mission_id;
        dt = m.dt_s;
        x0 = b.position_m.x;
        y0 = b.position_m.y;
        h0 = b.heading_rad;
      }
      if (mission_id.empty()) {
        std::cerr << "uavcov-cyclone: UAV " << o.id << " is not in the roster\n";
        std::exit(2);
      }
      std::cout << "cyclone: briefed on " << m.scenario_name << " as UAV " << o.id << std::endl;
      write_state(0);  // the world takes us into the team on our first state
    });
    take_all<uavcov_wire_Clock>(bus.clock, [&](const uavcov_wire_Clock& c) {
      if (mission_id.empty() || mission_id != c.mission_id) return;
      if (c.finished) {
        finished = true;
        return;
      }
      for (std::uint32_t i = 0; i < c.states._length; ++i) {
        if (c.states._buffer[i].uav_id == o.id) ++relayed;
      }
      for (std::uint32_t i = 0; i < c.frames._length; ++i) {
        const uavcov_wire_CameraFrame& f = c.frames._buffer[i];
        if (f.uav_id != o.id || (answered > 0 && f.tick <= last_tick)) continue;
        write_state(f.tick + 1);  // lockstep: tick k's frame is answered with the state of k + 1
        last_tick = f.tick;
        ++answered;
      }
    });
    // Between writes the lease is kept by asserting, as UavNode does.
    if (!mission_id.empty() && now_s() >= last_write + 0.25) {
      check(dds_assert_liveliness(writer), "assert liveliness");
      last_write = now_s();
    }
  }
  std::cout << "cyclone: UAV " << o.id << " answered " << answered << " ticks, relayed by the "
            << "world in " << relayed << " clocks"
            << (finished ? ", to the mission's end" : ", no end of the mission in time") << std::endl;
  return finished ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  return o.mode == "read" ? read_states(o) : fly(o);
}
