#include "security.hpp"

#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace uavcov::wire {

SecurityFiles security_files(const std::filesystem::path& dir, const std::string& identity) {
  return {dir / "ca.pem", dir / "governance.p7s", dir / (identity + ".pem"),
          dir / (identity + ".key"), dir / (identity + ".permissions.p7s")};
}

std::vector<std::pair<std::string, std::string>> security_properties(
    const std::filesystem::path& dir, const std::string& identity) {
  if (identity.empty()) throw std::runtime_error("--security needs an identity (internal error)");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw std::runtime_error("--security: '" + dir.string() +
                             "' is not a folder (make one with 'uavcov certs DIR --uavs N')");
  }
  // Absolute: Fast DDS opens the files later, and file:// URIs must not depend on the cwd.
  const SecurityFiles f = security_files(std::filesystem::absolute(dir), identity);
  for (const auto* p : {&f.ca_certificate, &f.governance, &f.certificate, &f.private_key,
                        &f.permissions}) {
    if (!std::filesystem::is_regular_file(*p, ec) || ::access(p->c_str(), R_OK) != 0) {
      throw std::runtime_error("--security: no readable " + p->filename().string() + " in '" +
                               dir.string() + "' for identity '" + identity +
                               "' (make it with 'uavcov certs " + dir.string() + " --uavs N')");
    }
  }
  const auto uri = [](const std::filesystem::path& p) { return "file://" + p.string(); };
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", uri(f.ca_certificate)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(f.certificate)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", uri(f.private_key)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(f.ca_certificate)},
      {"dds.sec.access.builtin.Access-Permissions.governance", uri(f.governance)},
      {"dds.sec.access.builtin.Access-Permissions.permissions", uri(f.permissions)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

namespace {

// DDS Security 1.1, 9.3.2.5.2: the top bit set, then the first 47 bits of the SHA-256 of the
// subject name's DER encoding.
IdentityKey key_of_subject(const X509_NAME* name, const std::string& identity) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (name == nullptr || X509_NAME_digest(name, EVP_sha256(), md, &length) != 1 || length < 6) {
    throw std::runtime_error("cannot hash the certificate subject of '" + identity + "'");
  }
  IdentityKey key{};
  key[0] = static_cast<std::uint8_t>(0x80 | (md[0] >> 1));
  for (std::size_t i = 1; i < key.size(); ++i) {
    key[i] = static_cast<std::uint8_t>((md[i - 1] << 7) | (md[i] >> 1));
  }
  return key;
}

}  // namespace

IdentityKey identity_key(const std::string& identity) {
  const std::unique_ptr<X509_NAME, decltype(&X509_NAME_free)> name(X509_NAME_new(), X509_NAME_free);
  const auto add = [&](const char* field, const std::string& value) {
    return name && X509_NAME_add_entry_by_txt(name.get(), field, MBSTRING_UTF8,
                                              reinterpret_cast<const unsigned char*>(value.c_str()),
                                              -1, -1, 0) == 1;
  };
  // The subject in the certificate's order: O first, then CN (tools/certs).
  if (!add("O", kCertificateOrganisation) || !add("CN", identity)) {
    throw std::runtime_error("cannot make the certificate subject of '" + identity + "'");
  }
  return key_of_subject(name.get(), identity);
}

IdentityKey identity_key(const std::filesystem::path& dir, const std::string& identity) {
  const std::filesystem::path file = security_files(dir, identity).certificate;
  const std::unique_ptr<FILE, decltype(&std::fclose)> in(std::fopen(file.c_str(), "rb"), std::fclose);
  if (!in) return identity_key(identity);
  const std::unique_ptr<X509, decltype(&X509_free)> certificate(
      PEM_read_X509(in.get(), nullptr, nullptr, nullptr), X509_free);
  if (!certificate) {
    throw std::runtime_error("--security: " + file.string() + " is not a PEM certificate");
  }
  return key_of_subject(X509_get_subject_name(certificate.get()), identity);
}

}  // namespace uavcov::wire
