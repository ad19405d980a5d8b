// The GUID prefix heads that DDS Security derives from our certificates' subjects, against the
// ones Fast DDS 2.9 put on the wire: participants authenticated with `uavcov certs` files for
// uav1 and uav2, captured on loopback with tshark (`-T fields -e rtps.guidPrefix`), 2026-12-17.
// The derivation is the subject's (O=uavcov, CN=<identity>), not the key's: any CA gives these.
#include "security.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace uavcov::wire {
namespace {

std::string hex(const IdentityKey& key) {
  std::string out;
  for (const std::uint8_t b : key) {
    char two[3];
    std::snprintf(two, sizeof two, "%02x", b);
    out += two;
  }
  return out;
}

TEST(IdentityKey, IsTheGuidPrefixHeadFastDdsGivesAParticipantWithThatCertificate) {
  EXPECT_EQ(hex(identity_key("uav1")), "afe080a7329a");
  EXPECT_EQ(hex(identity_key("uav2")), "e90e179e0555");
}

TEST(IdentityKey, DiffersBetweenIdentitiesAndHasTheTopBitSet) {
  EXPECT_NE(identity_key("uav1"), identity_key("uav10"));
  EXPECT_NE(identity_key("uav1"), identity_key("world"));
  for (const char* who : {"uav1", "uav7", "world", "monitor"}) EXPECT_GE(identity_key(who)[0], 0x80) << who;
}

// A self-signed certificate for `subject` as DIR/uav1.pem, made by the openssl command line.
void make_certificate(const std::filesystem::path& dir, const std::string& subject) {
  std::filesystem::create_directories(dir);
  const std::string command = "openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 1 -subj '" +
                              subject + "' -keyout '" + (dir / "uav1.key").string() + "' -out '" +
                              (dir / "uav1.pem").string() + "' 2>/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

TEST(IdentityKey, ComesFromTheSubjectOfTheFoldersOwnCertificate) {
  const std::filesystem::path root = ::testing::TempDir() + "uavcov-identity-key";
  std::filesystem::remove_all(root);
  // GIVEN a certificate with the subject `uavcov certs` gives: the key Fast DDS put on the wire
  make_certificate(root / "ours", "/O=uavcov/CN=uav1");
  EXPECT_EQ(hex(identity_key(root / "ours", "uav1")), "afe080a7329a");
  // a PKI of one's own, whose subjects read otherwise: the key of that subject, not of ours
  make_certificate(root / "theirs", "/C=DE/O=Field Lab/CN=uav1");
  EXPECT_NE(identity_key(root / "theirs", "uav1"), identity_key("uav1"));
  make_certificate(root / "theirs-again", "/C=DE/O=Field Lab/CN=uav1");
  EXPECT_EQ(identity_key(root / "theirs-again", "uav1"), identity_key(root / "theirs", "uav1"));
  // a folder without that identity's certificate (a host holding only its own): ours
  EXPECT_EQ(hex(identity_key(root / "ours", "uav2")), "e90e179e0555");
  // and a file that is no certificate: an error, not a key that matches nobody
  std::ofstream(root / "ours" / "uav3.pem") << "not a certificate\n";
  EXPECT_THROW(identity_key(root / "ours", "uav3"), std::runtime_error);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace uavcov::wire
