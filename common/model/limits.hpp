#pragma once
// How large a mission may be: one set of bounds for the scenario loader (which refuses a file
// beyond them, naming the key) and for the wire (which drops a sample beyond them), so that
// whatever `uavcov check` accepts also flies distributed. Far beyond any mission the paper or
// the shipped scenarios fly, small enough that no input and no sample can make a process
// allocate without limit.
#include <cstddef>
#include <cstdint>

namespace uavcov::limits {

inline constexpr std::size_t kMaxTeam = 1024;              // UAVs in the roster
inline constexpr std::size_t kMaxTargets = 4096;
inline constexpr std::size_t kMaxPathPoints = 4096;        // points of one target's path
inline constexpr std::size_t kMaxMissionPathPoints = 65536;  // of every path together (1 MB briefing)
inline constexpr std::size_t kMaxRoadNodes = 65536;
inline constexpr std::size_t kMaxRoadEdges = 262144;
inline constexpr std::size_t kMaxText = 4096;              // name, description, mission id (bytes)

inline constexpr double kMaxRegion = 1e6;                  // m, region width and height
// Positions on the wire: the region and far around it (a UAV may fly outside the region).
inline constexpr double kMaxCoordinate = 10.0 * kMaxRegion;  // m
inline constexpr double kMaxSpeed = 1e4;                   // m/s, vmax and every speed
inline constexpr double kMaxAltitude = 1e5;                // m, camera altitude, heights
inline constexpr double kMaxHeadingDeg = 360.0;            // |heading_deg| of a UAV's start
// Ticks of a mission (duration / dt): 11 days at the paper's 0.1 s.
inline constexpr std::int64_t kMaxTicks = 10'000'000;
// Rows the report's trajectories keep (ticks recorded x (UAVs + targets)): output.trajectory_period
// thins them.
inline constexpr std::int64_t kMaxTrajectoryRows = 20'000'000;
// Lanes of a coverage path or a search pattern: the region's span over the lane spacing.
inline constexpr int kMaxLanes = 100000;
// Procedural terrain: hills and ridges, and the work of drawing them (grid nodes x bumps).
inline constexpr int kMaxHills = 1000;
inline constexpr int kMaxRidges = 1000;
inline constexpr double kMaxTerrainWork = 1e9;

// Input files: a scenario, an elevation grid (2 million nodes as text or GeoTIFF).
inline constexpr std::uintmax_t kMaxScenarioBytes = 16u << 20;
inline constexpr std::uintmax_t kMaxElevationBytes = 256u << 20;

}  // namespace uavcov::limits
