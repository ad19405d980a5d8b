# The DDS runtime: the bus seam over Fast DDS (dds_bus), a process's participant (transports,
# discovery server, security), the QoS of every topic, and what Fast DDS tells about writers'
# liveliness.
add_library(uavcov_dds STATIC
  dds_bus.cpp
  participant.cpp
  qos.cpp
  security.cpp
)
target_include_directories(uavcov_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# OpenSSL (Fast DDS's own crypto library) hashes certificate subjects into the GUID prefixes DDS
# Security derives from them (security.cpp: binding a UAV's id to its certificate).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# Boost.PropertyTree reads which elements a per-topic profile names (qos.cpp).
target_link_libraries(uavcov_dds PUBLIC uavcov_wire uavcov_nodes PRIVATE Boost::headers OpenSSL::Crypto uavcov_warnings)
