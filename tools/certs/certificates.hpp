#pragma once
// The certificates and signed documents of a secured team (DDS Security), made with the openssl
// binary: one CA, an identity per process (world, monitor, uav<N>), the governance document and
// a permissions document per identity. `uavcov certs` and `uavcov run --secure` share this.
#include <filesystem>
#include <string>
#include <vector>

namespace uavcov::tools {

// "world", "monitor", then "uav<id>" for each id, in that order.
std::vector<std::string> team_identities(const std::vector<int>& uav_ids);

// The topics (topics.hpp) that some identity of the team may neither publish nor subscribe to:
// the governance encrypts their payloads with keys of their own.
std::vector<std::string> topics_not_open_to_every_identity();

// The governance document (unsigned text): who may join, what is protected and how.
std::string governance_xml();

// The permissions document (unsigned text) of one identity, valid from `not_before` to
// `not_after` (UTC, "YYYY-MM-DDTHH:MM:SS"). @throws std::invalid_argument for an identity that
// is none of world, monitor, uav<N>.
std::string permissions_xml(const std::string& identity, const std::string& not_before,
                            const std::string& not_after);

struct CertificateReport {
  bool new_ca = false;               // the CA was made now: every identity is new
  std::vector<std::string> created;  // identities whose files were made now
  std::vector<std::string> reused;   // identities whose files were valid and kept
};

// Makes `dir` hold valid files for every identity, keeping what is already there and valid
// (signed by the folder's CA, matching key, not expiring within a day, documents as this version
// writes them) unless `force`. Keys are mode 0600, the folder 0700.
// @throws std::runtime_error with what failed (openssl's own message included).
CertificateReport ensure_certificates(const std::filesystem::path& dir,
                                      const std::vector<std::string>& identities, bool force);

}  // namespace uavcov::tools
