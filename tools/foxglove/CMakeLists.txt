# The monitor's live view: a Foxglove WebSocket server (Boost.Beast, header-only in Debian's
# Boost) and what the view publishes from the ticks the monitor records. No DDS.
find_package(Threads REQUIRED)
add_library(uavcov_foxglove STATIC
  foxglove_server.cpp
  live_view.cpp
)
target_include_directories(uavcov_foxglove PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_foxglove
  PUBLIC uavcov_nodes Threads::Threads
  PRIVATE uavcov_warnings Boost::boost nlohmann_json::nlohmann_json)
