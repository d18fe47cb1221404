#pragma once

#include <optional>
#include <string_view>

namespace sceam {

// What the scan matcher did with a scan. Every status but kMatched means the pose is the
// odometry prior; the scan is inserted into the maps either way.
enum class MatchStatus {
  kMatched,             // ICP's pose was accepted
  kFirstScan,           // nothing to match against yet
  kDisabled,            // scan matching is switched off
  kTooFewPoints,        // too few returns to constrain a match
  kNotConverged,        // ICP failed (no correspondences, degenerate estimate)
  kRejectedFitness,     // too little of the scan landed on the map, or too loosely
  kRejectedCorrection,  // ICP moved the prior implausibly far
};

inline const char* ToString(MatchStatus status) {
  switch (status) {
    case MatchStatus::kMatched:
      return "matched";
    case MatchStatus::kFirstScan:
      return "first_scan";
    case MatchStatus::kDisabled:
      return "disabled";
    case MatchStatus::kTooFewPoints:
      return "too_few_points";
    case MatchStatus::kNotConverged:
      return "not_converged";
    case MatchStatus::kRejectedFitness:
      return "rejected_fitness";
    case MatchStatus::kRejectedCorrection:
      return "rejected_correction";
  }
  return "unknown";
}

// The status ToString names; none for any other name.
inline std::optional<MatchStatus> MatchStatusFromString(std::string_view name) {
  for (const MatchStatus status :
       {MatchStatus::kMatched, MatchStatus::kFirstScan, MatchStatus::kDisabled,
        MatchStatus::kTooFewPoints, MatchStatus::kNotConverged, MatchStatus::kRejectedFitness,
        MatchStatus::kRejectedCorrection}) {
    if (name == ToString(status)) return status;
  }
  return std::nullopt;
}

// A match was attempted and refused (the benchmark's "rejected matches").
inline bool IsRejected(MatchStatus status) {
  return status == MatchStatus::kNotConverged || status == MatchStatus::kRejectedFitness ||
         status == MatchStatus::kRejectedCorrection || status == MatchStatus::kTooFewPoints;
}

}  // namespace sceam
