#pragma once
// DDS Security for a participant: the files of one identity in a folder made by `uavcov certs`,
// and the Fast DDS properties that turn on authentication (PKI-DH), access control
// (Permissions) and encryption (AES-GCM-GMAC) with them. No DDS header here: the certificate
// generator in tools/ shares the file names without depending on Fast DDS.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace uavcov::wire {

// Where `uavcov certs` puts each file. One CA signs both the identities and the governance and
// permissions documents (DDS Security allows one CA in both roles).
struct SecurityFiles {
  std::filesystem::path ca_certificate;  // ca.pem: identity CA and permissions CA
  std::filesystem::path governance;      // governance.p7s: signed by the CA
  std::filesystem::path certificate;     // <identity>.pem: signed by the CA
  std::filesystem::path private_key;     // <identity>.key: mode 0600
  std::filesystem::path permissions;     // <identity>.permissions.p7s: signed by the CA
};

// The organisation in every certificate's subject (O=uavcov, CN=<identity>).
inline constexpr const char* kCertificateOrganisation = "uavcov";

SecurityFiles security_files(const std::filesystem::path& dir, const std::string& identity);

// The participant properties for `identity` (world, monitor, uav<N>) in `dir`.
// @throws std::runtime_error naming the first file that is missing or unreadable, so that a
// process fails before it joins the bus rather than with Fast DDS's log lines.
std::vector<std::pair<std::string, std::string>> security_properties(
    const std::filesystem::path& dir, const std::string& identity);

// The first six bytes of the GUID prefix of every participant that authenticated with the
// certificate of `identity` (subject O=uavcov, CN=<identity>, as `uavcov certs` makes it). DDS
// Security derives them from the SHA-256 of the certificate's subject name (its DER encoding),
// and Fast DDS 2.9's PKI-DH handshake refuses a participant whose GUID does not come from its
// certificate ("Bad participant_key's 47bits in c.pdata"): on a secured bus, a writer's GUID
// says which certificate its participant holds. Checked against real participants by
// tests/security (case liar).
using IdentityKey = std::array<std::uint8_t, 6>;
IdentityKey identity_key(const std::string& identity);
// The same for the certificate `dir` holds for `identity` (<identity>.pem), from its own
// subject: a PKI of one's own names its subjects as it likes. Without a readable certificate
// there, the subject `uavcov certs` gives (above): a host may hold only its own identity.
// @throws std::runtime_error when the file is there but is not a PEM certificate.
IdentityKey identity_key(const std::filesystem::path& dir, const std::string& identity);

}  // namespace uavcov::wire
