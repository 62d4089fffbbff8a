// The survey product, made from a station log (TelemetryLog's CSV) after a survey mission:
//   survey.csv      t, x_m (North), y_m (East), depth_m, turbidity_ntu, turbidity_status:
//                   every row of the log; x and y are dead reckoning from where the log began
//   profile.csv     depth bins: depth_m (centre), n, mean_ntu, std_ntu (and true_mean_ntu for
//                   a simulated vehicle), from the settled readings only
//   survey.json     the numbers: readings, flagged rows, track length, the profile, and for a
//                   simulated vehicle the dead-reckoning and profile errors against the truth
//   survey_profile.{svg,png}  turbidity against depth (readings and the binned profile)
//   survey_track.{svg,png}    the track coloured by turbidity (plan view) and the curtain
//                             (depth against distance run, coloured by turbidity)
// A reading counts for the profile once the depth setpoint has stood still for settle_s (past
// the depth loop's overshoot, Tp about 3 s) and the depth is within settle_tolerance_m of it:
// the sensor's lag (0.5 s) would otherwise smear the layers over the descent between levels. Flagged rows (a rail, no reading) never become numbers.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace microrov::station {

struct SurveyOptions {
  double bin_m = 0.1;               // depth bin of the profile
  double settle_s = 5.0;            // the depth setpoint unchanged this long ...
  double settle_tolerance_m = 0.05; // ... and the depth this close to it
  std::size_t min_bin_readings = 5; // fewer: the bin is left out
  bool figures = true;              // render the SVG and PNG figures (gnuplot)
};

struct ProfileBin {
  double depth_m = 0.0;  // centre
  std::size_t n = 0;
  double mean_ntu = 0.0, std_ntu = 0.0;
  std::optional<double> true_mean_ntu;  // a simulated vehicle: the water at the same samples
};

struct SurveyResult {
  std::vector<ProfileBin> profile;
  std::size_t rows = 0, readings = 0, rail = 0, below_zero = 0, missing = 0;
  double track_length_m = 0.0;
  nlohmann::json summary;           // what survey.json holds
  std::vector<std::string> files;   // written, in out_dir
};

// Reads log_csv and writes the product to out_dir (created if needed). Throws
// std::runtime_error naming the file and line for a log it cannot read, std::invalid_argument
// for bad options.
SurveyResult make_survey(const std::string& log_csv, const std::string& out_dir, const SurveyOptions& opt = {});

}  // namespace microrov::station
