#pragma once

#include <optional>
#include <string>
#include <vector>

namespace spall::io
{
  /** One panel of a figure: labelled points joined in their order, on linear or log axes. */
  struct PlotPanel
  {
    std::string title, x_label, y_label;
    bool log_x = false, log_y = false;
    std::vector<double> x, y;
    /** Written beside each point (may be empty). */
    std::vector<std::string> point_labels;
    /** A horizontal dashed line (a reference value) and its legend. */
    std::optional<double> reference;
    std::string reference_label;
  };

  /**
   * A figure of panels side by side as an SVG document, readable in any browser: the
   * plots of `spall study`. Points that cannot be drawn (NaN, or not positive on a log
   * axis) are left out.
   */
  std::string svg_figure (const std::string &title, const std::vector<PlotPanel> &panels);
} // namespace spall::io
