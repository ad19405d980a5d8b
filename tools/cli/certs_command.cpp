// uavcov certs: the certificates and signed documents of a secured team (docs/security.md).
#include "certificates.hpp"
#include "commands.hpp"
#include "scenario_options.hpp"

#include <iostream>

namespace po = boost::program_options;

namespace uavcov::tools {

int certs_command(const std::vector<std::string>& args) {
  std::string dir;
  int uavs = 0;
  bool force = false;
  po::options_description options("uavcov certs DIR --uavs N [options]");
  options.add_options()
      ("help,h", "show this help")
      ("dir", po::value(&dir), "folder for the files (made if missing)")
      ("uavs", po::value(&uavs), "identities uav1 ... uavN are made, beside world and monitor")
      ("force", po::bool_switch(&force), "make a new CA and every file, even if valid ones exist");
  bool help = false;
  if (!parse_command_line(args, options, "dir", &help)) return kExitUsage;
  if (help) {
    std::cout << options << R"(
Makes with openssl a CA (ECDSA P-256), an identity certificate and key for world, monitor and
uav1 ... uavN, the signed governance document and each identity's signed permissions: only the
world writes mission, terrain, clock, camera and target truth; a UAV writes only its state and
its team belief; the monitor writes nothing. Valid files already in DIR are kept (--force
remakes them). Then every process takes --security DIR. See docs/security.md.
)";
    return kExitOk;
  }
  if (dir.empty()) {
    std::cerr << "uavcov certs: give the folder: uavcov certs DIR --uavs N\n";
    return kExitUsage;
  }
  if (uavs < 1 || uavs > 10000) {
    std::cerr << "uavcov certs: --uavs must be a number of UAVs in 1-10000\n";
    return kExitUsage;
  }
  std::vector<int> ids;
  for (int id = 1; id <= uavs; ++id) ids.push_back(id);
  try {
    const CertificateReport r = ensure_certificates(dir, team_identities(ids), force);
    std::cout << "uavcov certs: " << dir << ": " << (r.new_ca ? "new CA, " : "")
              << r.created.size() << " identities made, " << r.reused.size() << " kept\n";
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "uavcov certs: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace uavcov::tools
