#pragma once

#include <ostream>
#include <string>

namespace spall::calibration
{
  /**
   * `spall calibrate elastic FILE.prm --output DIR`: reads subsection `Elastic
   * calibration` of FILE, runs calibrate_elastic() in DIR, writes its files there
   * (write_calibration) and plots them into DIR/elastic_calibration.png with
   * scripts/plot_calibration.py when python3 and matplotlib are present. One process.
   */
  void calibrate_elastic_command (const std::string &file, const std::string &directory,
                                  std::ostream &log);

  /**
   * `spall calibrate fracture FILE.prm --output DIR`: reads subsection `Fracture
   * calibration` of FILE, runs calibrate_fracture() in DIR, writes its files there
   * (write_fracture_calibration) and plots them into DIR/fracture_calibration.png
   * (scripts/plot_fracture_calibration.py). Throws if it did not converge.
   */
  void calibrate_fracture_command (const std::string &file, const std::string &directory, std::ostream &log);
} // namespace spall::calibration
