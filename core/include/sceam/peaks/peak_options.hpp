#pragma once

namespace sceam {

enum class PeakRule {
  kLocalMaximum,  // scikit-image peak_local_max: maxima of a (2d+1)² window, spaced d apart
  kProminence,    // maxima that stand min_prominence above the saddle to any higher peak
};

enum class NormalizeOver {
  kWholeMesh,  // as the reference: includes the GP's extrapolation outside the plan
  kInterior,   // only cells inside the prepared plan
};

struct PeakOptions {
  PeakRule rule = PeakRule::kLocalMaximum;
  NormalizeOver normalize_over = NormalizeOver::kWholeMesh;
  // Local-maximum rule. min_distance_cells < 0: round(min_distance_fraction * mesh size).
  int min_distance_cells = -1;
  double min_distance_fraction = 0.1;
  double threshold_abs = 0.3;  // on the normalised mesh, strict (>)
  double threshold_rel = 0.0;  // fraction of the normalised maximum
  bool exclude_border = false;
  // Prominence rule, in metres of predicted depth (not normalised, so that a doorway
  // means the same on every plan).
  double min_prominence_m = 0.25;
  double min_depth_m = 0.5;
  // Adds peaks where nothing is seen within this radius (0 disables); see coverage_peaks.
  double coverage_radius_m = 0.0;
  // > 0: each prominent peak moves to the centre of its plateau this close below it (see
  // plateau_centre); 0 keeps the highest cell, as the method does.
  double plateau_tolerance_m = 0.0;
};

}  // namespace sceam
