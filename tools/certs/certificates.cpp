#include "certificates.hpp"

#include "security.hpp"
#include "topics.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <optional>
#include <random>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <system_error>

extern char** environ;

namespace uavcov::tools {

namespace {

namespace fs = std::filesystem;
using wire::SecurityFiles;

constexpr int kCaDays = 3650;
constexpr int kIdentityDays = 365;
constexpr int kRenewWithinSeconds = 86400;  // a file expiring within a day is remade
constexpr const char* kOrganisation = wire::kCertificateOrganisation;

// Topic names of topics.hpp.
struct Grant {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

bool is_uav_identity(const std::string& identity) {
  static const std::regex uav("uav[1-9][0-9]*");
  return std::regex_match(identity, uav);
}

// The access rules of DESIGN.md's topic table: a process may write only what it owns and read
// only what it needs. The camera frames travel inside the clock sample, so "only the world
// writes camera data" is "only the world writes the clock".
Grant grant_of(const std::string& identity) {
  using namespace wire::topics;
  if (identity == "world") {
    return {{kMission, kTerrain, kClock, kTargetTruth}, {kUavState, kUavPresence}};
  }
  if (identity == "monitor") {
    return {{}, {kMission, kTerrain, kClock, kUavState, kUavPresence, kTeamBelief, kTargetTruth}};
  }
  if (is_uav_identity(identity)) {
    // uav_state (and its presence): teammates in real time, and at start-up a second UAV with
    // the same id.
    return {{kUavState, kUavPresence, kTeamBelief},
            {kMission, kTerrain, kClock, kUavState, kUavPresence, kTeamBelief}};
  }
  throw std::invalid_argument("unknown security identity '" + identity +
                              "' (expected world, monitor or uav<N>)");
}

std::string subject_name(const std::string& identity) {
  return "CN=" + identity + ",O=" + kOrganisation;  // RFC 2253 order, as Fast DDS compares it
}

// ---- running openssl ------------------------------------------------------------------------

struct Output {
  int status = 0;  // exit code; -1 when killed by a signal
  std::string out, err;
};

// Runs `openssl ARGS...` to completion with stdin from /dev/null, collecting its output.
// @throws std::runtime_error when it cannot be started.
Output openssl(const std::vector<std::string>& args) {
  int out_pipe[2], err_pipe[2];
  if (::pipe2(out_pipe, O_CLOEXEC) != 0) throw std::system_error(errno, std::generic_category(), "pipe");
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
    ::close(out_pipe[0]);
    ::close(out_pipe[1]);
    throw std::system_error(errno, std::generic_category(), "pipe");
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], 2);
  std::vector<std::string> argv_text = {"openssl"};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int spawned = ::posix_spawnp(&pid, "openssl", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  if (spawned != 0) {
    ::close(out_pipe[0]);
    ::close(err_pipe[0]);
    throw std::runtime_error(std::string("cannot run openssl: ") + std::strerror(spawned) +
                             " (is it installed and on PATH?)");
  }
  Output result;
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* into[2] = {&result.out, &result.err};
  // Both pipes at once: a child blocked on a full stderr pipe must not wait for us forever.
  while (fds[0].fd >= 0 || fds[1].fd >= 0) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      char buffer[4096];
      const ssize_t n = ::read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        into[i]->append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
      }
    }
  }
  int raw = 0;
  while (::waitpid(pid, &raw, 0) < 0 && errno == EINTR) {
  }
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return result;
}

// openssl that must succeed. @throws std::runtime_error with its stderr.
std::string must(const std::vector<std::string>& args, const std::string& what) {
  Output o = openssl(args);
  if (o.status != 0) {
    while (!o.err.empty() && (o.err.back() == '\n' || o.err.back() == '\r')) o.err.pop_back();
    throw std::runtime_error("openssl failed to " + what + ": " + o.err);
  }
  return o.out;
}

bool succeeds(const std::vector<std::string>& args) { return openssl(args).status == 0; }

// ---- files ----------------------------------------------------------------------------------

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
}

// An empty file only its owner can read, for openssl to write a private key into: the key never
// exists with looser permissions, whatever the umask.
void make_private_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0 || ::fchmod(fd, 0600) != 0) {
    if (fd >= 0) ::close(fd);
    throw std::system_error(errno, std::generic_category(), "cannot create " + path.string());
  }
  ::close(fd);
}

std::string utc_text(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  ::gmtime_r(&seconds, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &tm);
  return text;
}

std::string without_carriage_returns(std::string text) {
  text.erase(std::remove(text.begin(), text.end(), '\r'), text.end());
  return text;
}

// The signed text of an S/MIME document, when its signature chains to `ca`.
std::optional<std::string> verified_text(const fs::path& document, const fs::path& ca) {
  Output o = openssl({"smime", "-verify", "-text", "-in", document.string(), "-CAfile", ca.string(),
                      "-purpose", "any"});
  if (o.status != 0) return std::nullopt;
  return without_carriage_returns(o.out);
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

bool certificate_current(const fs::path& cert) {
  return succeeds({"x509", "-in", cert.string(), "-noout", "-checkend",
                   std::to_string(kRenewWithinSeconds)});
}

bool key_matches(const fs::path& key, const fs::path& cert) {
  const Output a = openssl({"pkey", "-in", key.string(), "-pubout"});
  const Output b = openssl({"x509", "-in", cert.string(), "-noout", "-pubkey"});
  return a.status == 0 && b.status == 0 && !a.out.empty() && a.out == b.out;
}

bool ca_valid(const fs::path& dir) {
  const fs::path ca = dir / "ca.pem";
  return is_file(ca) && certificate_current(ca) &&
         succeeds({"verify", "-CAfile", ca.string(), ca.string()});
}

bool ca_key_valid(const fs::path& dir) {
  return is_file(dir / "ca.key") && key_matches(dir / "ca.key", dir / "ca.pem");
}

// Signed by the folder's CA, and the very text this version writes.
bool governance_valid(const fs::path& dir) {
  const SecurityFiles f = wire::security_files(dir, "world");
  const auto text = is_file(f.governance) ? verified_text(f.governance, f.ca_certificate)
                                         : std::nullopt;
  return text && *text == governance_xml();
}

std::string tag(const std::string& text, const std::string& name) {
  const std::regex re("<" + name + ">([^<]*)</" + name + ">");
  std::smatch m;
  return std::regex_search(text, m, re) ? m[1].str() : std::string();
}

bool identity_valid(const fs::path& dir, const std::string& identity) {
  const SecurityFiles f = wire::security_files(dir, identity);
  if (!is_file(f.certificate) || !is_file(f.private_key) || !is_file(f.permissions)) return false;
  struct stat st {};
  if (::stat(f.private_key.c_str(), &st) != 0 || (st.st_mode & 077) != 0) return false;
  if (!succeeds({"verify", "-CAfile", f.ca_certificate.string(), f.certificate.string()})) {
    return false;
  }
  // One call for subject, public key and expiry: the checks run on every `uavcov run --secure`.
  const Output cert = openssl({"x509", "-in", f.certificate.string(), "-noout", "-subject",
                               "-nameopt", "RFC2253", "-pubkey", "-checkend",
                               std::to_string(kRenewWithinSeconds)});
  const std::string subject_line = "subject=" + subject_name(identity) + "\n";
  if (cert.status != 0 || cert.out.rfind(subject_line, 0) != 0) return false;
  const Output key = openssl({"pkey", "-in", f.private_key.string(), "-pubout"});
  if (key.status != 0 || key.out.empty() ||
      cert.out.find(key.out, subject_line.size()) != subject_line.size()) {
    return false;
  }
  const auto text = verified_text(f.permissions, f.ca_certificate);
  if (!text) return false;
  // Same document as this version writes, and not expiring within a day.
  const std::string not_after = tag(*text, "not_after");
  const std::string renew_by =
      utc_text(std::chrono::system_clock::now() + std::chrono::seconds(kRenewWithinSeconds));
  return *text == permissions_xml(identity, tag(*text, "not_before"), not_after) &&
         not_after > renew_by;  // same fixed-width format: text order is time order
}

std::string random_serial() {
  std::random_device device;
  std::uniform_int_distribution<unsigned long long> pick(1ull << 56, ~0ull >> 1);
  std::ostringstream text;
  text << "0x" << std::hex << pick(device);
  return text.str();
}

void sign(const fs::path& dir, const fs::path& text, const fs::path& signed_file) {
  must({"smime", "-sign", "-text", "-in", text.string(), "-out", signed_file.string(), "-signer",
        (dir / "ca.pem").string(), "-inkey", (dir / "ca.key").string()},
       "sign " + text.string());
}

void make_ca(const fs::path& dir) {
  make_private_file(dir / "ca.key");
  must({"ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", (dir / "ca.key").string()},
       "make the CA key");
  must({"req", "-x509", "-new", "-key", (dir / "ca.key").string(), "-sha256", "-days",
        std::to_string(kCaDays), "-subj", std::string("/O=") + kOrganisation + "/CN=uavcov CA",
        "-set_serial", random_serial(), "-out", (dir / "ca.pem").string()},
       "make the CA certificate");
}

void make_governance(const fs::path& dir) {
  write_text(dir / "governance.xml", governance_xml());
  sign(dir, dir / "governance.xml", dir / "governance.p7s");
}

void make_identity(const fs::path& dir, const std::string& identity) {
  const SecurityFiles f = wire::security_files(dir, identity);
  const fs::path request = dir / (identity + ".csr");
  const fs::path extensions = dir / (identity + ".ext");
  make_private_file(f.private_key);
  must({"ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", f.private_key.string()},
       "make the key of " + identity);
  must({"req", "-new", "-key", f.private_key.string(), "-subj",
        std::string("/O=") + kOrganisation + "/CN=" + identity, "-out", request.string()},
       "make the certificate request of " + identity);
  write_text(extensions,
             "basicConstraints = critical, CA:FALSE\nkeyUsage = critical, digitalSignature\n");
  must({"x509", "-req", "-in", request.string(), "-CA", f.ca_certificate.string(), "-CAkey",
        (dir / "ca.key").string(), "-set_serial", random_serial(), "-days",
        std::to_string(kIdentityDays), "-sha256", "-extfile", extensions.string(), "-out",
        f.certificate.string()},
       "sign the certificate of " + identity);
  fs::remove(request);
  fs::remove(extensions);
  const auto now = std::chrono::system_clock::now();
  // A day of slack before: clocks of the team's machines need not agree to the second.
  const std::string xml = permissions_xml(identity, utc_text(now - std::chrono::hours(24)),
                                          utc_text(now + std::chrono::hours(24 * kIdentityDays)));
  const fs::path xml_file = dir / (identity + ".permissions.xml");
  write_text(xml_file, xml);
  sign(dir, xml_file, f.permissions);
}

// Each topic under both namings (topics.hpp), so that one set of permissions serves a team
// started with or without --ros2-names.
std::string topic_list(const std::vector<std::string>& names, const char* indent) {
  std::string text;
  for (const auto naming : {wire::Naming::uavcov, wire::Naming::ros2}) {
    for (const std::string& n : names) {
      text += std::string(indent) + "<topic>" + wire::dds_topic_name(n, naming) + "</topic>\n";
    }
  }
  return text;
}

}  // namespace

std::vector<std::string> team_identities(const std::vector<int>& uav_ids) {
  std::vector<std::string> ids = {"world", "monitor"};
  for (const int id : uav_ids) ids.push_back("uav" + std::to_string(id));
  return ids;
}

namespace {

// The access rule of the topics named by `expression`, their payloads encrypted with keys of
// their own or not.
std::string topic_rule(const std::string& expression, bool payload_keys) {
  return R"(        <topic_rule>
          <topic_expression>)" + expression + R"(</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>NONE</metadata_protection_kind>
          <data_protection_kind>)" + (payload_keys ? "ENCRYPT" : "NONE") + R"(</data_protection_kind>
        </topic_rule>
)";
}

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

std::vector<std::string> topics_not_open_to_every_identity() {
  std::vector<std::string> topics;
  for (const char* topic : wire::topics::kAll) {
    // Every UAV identity has the same grant: uav1 stands for them all.
    for (const char* identity : {"world", "monitor", "uav1"}) {
      const Grant g = grant_of(identity);
      if (!has(g.publish, topic) && !has(g.subscribe, topic)) {
        topics.emplace_back(topic);
        break;
      }
    }
  }
  return topics;
}

std::string governance_xml() {
  // Every uavcov topic, under both namings (topics.hpp): discovery and liveliness protected,
  // read and write access checked against the permissions. Every RTPS message is encrypted and
  // authenticated as a whole (AES-GCM with its sender's participant key, which every
  // authenticated team member holds): nobody outside the team can read or forge any part of it
  // (header, GUIDs, data, heartbeats, acknowledgements, gaps). A topic that some team identity
  // may neither read nor write (the truth: the UAVs; the beliefs: the world) has its payloads
  // encrypted once more, with keys that only its writer's matched, authorised readers get, so
  // that such a member who sees the traffic still cannot read it. The first matching rule
  // applies, so those come before the catch-all. Nothing else is protected twice: Fast DDS 2.9
  // derives a session key (an HMAC) for every protected layer of every message it decodes, so
  // each layer costs per message; signing every message and encrypting every payload took twice
  // the layers of this (docs/benchmarks.md, "Security cost").
  std::string rules;
  for (const auto naming : {wire::Naming::uavcov, wire::Naming::ros2}) {
    for (const std::string& topic : topics_not_open_to_every_identity()) {
      rules += topic_rule(wire::dds_topic_name(topic, naming), true);
    }
  }
  for (const auto naming : {wire::Naming::uavcov, wire::Naming::ros2}) {
    rules += topic_rule(wire::dds_topic_name("uavcov/*", naming), false);
  }
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- uavcov governance, written by 'uavcov certs': only authenticated team members join. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>0</min><max>232</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
)" + rules + R"(      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string permissions_xml(const std::string& identity, const std::string& not_before,
                            const std::string& not_after) {
  const Grant g = grant_of(identity);
  std::string text = R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- uavcov permissions of ')" + identity + R"(', written by 'uavcov certs'. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="uavcov_)" + identity + R"(">
      <subject_name>)" + subject_name(identity) + R"(</subject_name>
      <validity>
        <not_before>)" + not_before + R"(</not_before>
        <not_after>)" + not_after + R"(</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range><min>0</min><max>232</max></id_range>
        </domains>
)";
  if (!g.publish.empty()) {
    text += "        <publish>\n          <topics>\n" + topic_list(g.publish, "            ") +
            "          </topics>\n        </publish>\n";
  }
  if (!g.subscribe.empty()) {
    text += "        <subscribe>\n          <topics>\n" + topic_list(g.subscribe, "            ") +
            "          </topics>\n        </subscribe>\n";
  }
  text += R"(      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
  return text;
}

CertificateReport ensure_certificates(const fs::path& dir,
                                      const std::vector<std::string>& identities, bool force) {
  for (const std::string& id : identities) grant_of(id);  // an unknown identity fails first
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw std::runtime_error("cannot create the folder '" + dir.string() + "': " + ec.message());
  }
  // It holds private keys: only the owner may list or read it.
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::replace, ec);
  if (ec) throw std::runtime_error("cannot restrict '" + dir.string() + "': " + ec.message());

  CertificateReport report;
  const bool ca_ok = !force && ca_valid(dir);
  if (!ca_ok) {
    make_ca(dir);
    report.new_ca = true;
  } else if (!ca_key_valid(dir)) {
    // A deployed folder may lack the CA key on purpose: fine while nothing needs signing.
    std::vector<std::string> bad;
    if (governance_valid(dir)) {
      for (const std::string& id : identities) {
        if (!identity_valid(dir, id)) bad.push_back(id);
      }
    } else {
      bad = {"governance.p7s"};
    }
    if (bad.empty()) {
      report.reused = identities;
      return report;
    }
    throw std::runtime_error("'" + dir.string() + "' has no usable ca.key to sign '" + bad.front() +
                             "' (missing or invalid); --force makes a new CA and every identity");
  }
  if (report.new_ca || !governance_valid(dir)) make_governance(dir);
  for (const std::string& id : identities) {
    if (!report.new_ca && identity_valid(dir, id)) {
      report.reused.push_back(id);
      continue;
    }
    make_identity(dir, id);
    report.created.push_back(id);
  }
  // What was just made must pass the same checks as what was kept, or the next run remakes it.
  for (const std::string& id : report.created) {
    if (!identity_valid(dir, id)) {
      throw std::runtime_error("the files made for '" + id + "' in '" + dir.string() +
                               "' do not check out (openssl version?)");
    }
  }
  return report;
}

}  // namespace uavcov::tools
