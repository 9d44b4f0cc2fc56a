#include <spall/io/svg_plot.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace spall::io
{
  namespace
  {
    constexpr double panel_width = 420., panel_height = 320., margin_left = 85., margin_right = 20.,
                     margin_top = 30., margin_bottom = 50., title_height = 30.;

    std::string
    escaped (const std::string &text)
    {
      std::string out;
      for (const char c : text)
        out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string (1, c);
      return out;
    }

    std::string
    number_text (const double x, const int digits = 4)
    {
      std::ostringstream s;
      s.precision (digits);
      s << x;
      return s.str ();
    }

    /** One axis: its range, log or not, and the map to pixels. */
    struct Axis
    {
      bool log = false;
      double low = 0., high = 1.;

      double
      coordinate (const double v) const
      {
        return log ? std::log10 (v) : v;
      }

      /** Fraction of the axis length at value @p v. */
      double
      fraction (const double v) const
      {
        return (coordinate (v) - low) / (high - low);
      }

      bool
      drawable (const double v) const
      {
        return std::isfinite (v) && (!log || v > 0.);
      }

      /** The range of the drawable values, widened by a margin (and to a finite width). */
      void
      fit (const std::vector<double> &values, const std::optional<double> extra)
      {
        std::vector<double> c;
        for (const double v : values)
          if (drawable (v))
            c.push_back (coordinate (v));
        if (extra && drawable (*extra))
          c.push_back (coordinate (*extra));
        if (c.empty ())
          c = {0., 1.};
        low = *std::min_element (c.begin (), c.end ());
        high = *std::max_element (c.begin (), c.end ());
        // A width far below the values (equal results, round-off apart) would give
        // ticks that the loop cannot step through: give it a floor.
        const double floor = log ? 1e-6 : 1e-9 * std::max ({std::abs (low), std::abs (high), 1e-300});
        const double width = std::max (high - low, floor);
        low -= 0.08 * width;
        high += 0.08 * width;
      }

      /**
       * Tick values: on a log axis decades (two or more of them), else 1, 2 and 5 of each
       * decade (three ticks or more); otherwise 1-2-5 steps.
       */
      std::vector<double>
      ticks () const
      {
        std::vector<double> t;
        if (log && high - low >= 2.)
          {
            const double step = std::ceil ((high - low) / 6.);
            for (double e = std::ceil (low); e <= high; e += step)
              t.push_back (std::pow (10., e));
            return t;
          }
        if (log)
          {
            for (double e = std::floor (low); e <= high; ++e)
              for (const double m : {1., 2., 5.})
                if (std::log10 (m) + e >= low && std::log10 (m) + e <= high)
                  t.push_back (m * std::pow (10., e));
            if (t.size () >= 3)
              return t;
            t.clear ();
          }
        const double from = log ? std::pow (10., low) : low, to = log ? std::pow (10., high) : high;
        const double raw = (to - from) / 5., scale = std::pow (10., std::floor (std::log10 (raw)));
        const double step = (raw / scale < 2. ? 2. : raw / scale < 5. ? 5. : 10.) * scale;
        for (int k = 0; k < 50; ++k) // never more than a dozen for a fitted range
          {
            const double v = (std::ceil (from / step) + k) * step;
            if (v > to)
              break;
            t.push_back (std::abs (v) < 1e-9 * step ? 0. : v);
          }
        return t;
      }

      /** Digits enough to tell neighbouring ticks apart. */
      int
      tick_digits (const std::vector<double> &t) const
      {
        if (t.size () < 2)
          return 3;
        double largest = 0., smallest_gap = std::abs (t[1] - t[0]);
        for (std::size_t k = 0; k < t.size (); ++k)
          {
            largest = std::max (largest, std::abs (t[k]));
            if (k > 0)
              smallest_gap = std::min (smallest_gap, std::abs (t[k] - t[k - 1]));
          }
        if (!(smallest_gap > 0.) || !(largest > 0.))
          return 3;
        return std::clamp (static_cast<int> (std::ceil (std::log10 (largest / smallest_gap))) + 1, 2, 12);
      }
    };

    void
    draw_panel (std::ostringstream &svg, const PlotPanel &p, const double left, const double top)
    {
      Axis ax{p.log_x}, ay{p.log_y};
      std::vector<double> shown_x, shown_y; // the axes span the points drawn
      for (std::size_t k = 0; k < p.x.size () && k < p.y.size (); ++k)
        if (ax.drawable (p.x[k]) && ay.drawable (p.y[k]))
          {
            shown_x.push_back (p.x[k]);
            shown_y.push_back (p.y[k]);
          }
      ax.fit (shown_x, std::nullopt);
      ay.fit (shown_y, p.reference);
      const double x0 = left + margin_left, y0 = top + panel_height - margin_bottom;
      const double w = panel_width - margin_left - margin_right, h = panel_height - margin_top - margin_bottom;
      auto px = [&] (const double v) { return x0 + ax.fraction (v) * w; };
      auto py = [&] (const double v) { return y0 - ay.fraction (v) * h; };
      svg << "<text x='" << left + panel_width / 2 << "' y='" << top + 18
          << "' text-anchor='middle' font-weight='bold'>" << escaped (p.title) << "</text>\n";
      svg << "<rect x='" << x0 << "' y='" << y0 - h << "' width='" << w << "' height='" << h
          << "' fill='none' stroke='black'/>\n";
      const std::vector<double> x_ticks = ax.ticks (), y_ticks = ay.ticks ();
      for (const double t : x_ticks)
        svg << "<line x1='" << px (t) << "' y1='" << y0 << "' x2='" << px (t) << "' y2='" << y0 - h
            << "' stroke='#ddd'/><text x='" << px (t) << "' y='" << y0 + 16 << "' text-anchor='middle'>"
            << number_text (t, ax.tick_digits (x_ticks)) << "</text>\n";
      for (const double t : y_ticks)
        svg << "<line x1='" << x0 << "' y1='" << py (t) << "' x2='" << x0 + w << "' y2='" << py (t)
            << "' stroke='#ddd'/><text x='" << x0 - 6 << "' y='" << py (t) + 4 << "' text-anchor='end'>"
            << number_text (t, ay.tick_digits (y_ticks)) << "</text>\n";
      svg << "<text x='" << x0 + w / 2 << "' y='" << y0 + 38 << "' text-anchor='middle'>" << escaped (p.x_label)
          << "</text>\n<text transform='translate(" << left + 13 << "," << y0 - h / 2
          << ") rotate(-90)' text-anchor='middle'>" << escaped (p.y_label) << "</text>\n";
      if (p.reference && ay.drawable (*p.reference))
        svg << "<line x1='" << x0 << "' y1='" << py (*p.reference) << "' x2='" << x0 + w << "' y2='"
            << py (*p.reference) << "' stroke='#c00' stroke-dasharray='6,4'/><text x='" << x0 + w - 4 << "' y='"
            << py (*p.reference) - 5 << "' text-anchor='end' fill='#c00'>" << escaped (p.reference_label)
            << "</text>\n";
      std::string line;
      for (std::size_t k = 0; k < p.x.size () && k < p.y.size (); ++k)
        {
          if (!ax.drawable (p.x[k]) || !ay.drawable (p.y[k]))
            continue;
          line += (line.empty () ? "" : " ") + number_text (px (p.x[k])) + "," + number_text (py (p.y[k]));
          svg << "<circle cx='" << px (p.x[k]) << "' cy='" << py (p.y[k]) << "' r='4' fill='#1f5fa8'/>\n";
          if (k < p.point_labels.size ())
            svg << "<text x='" << px (p.x[k]) + 6 << "' y='" << py (p.y[k]) - 6 << "' font-size='11'>"
                << escaped (p.point_labels[k]) << "</text>\n";
        }
      if (!line.empty ())
        svg << "<polyline points='" << line << "' fill='none' stroke='#1f5fa8'/>\n";
    }
  } // namespace

  std::string
  svg_figure (const std::string &title, const std::vector<PlotPanel> &panels)
  {
    const double width = panel_width * static_cast<double> (std::max<std::size_t> (panels.size (), 1)),
                 height = panel_height + title_height;
    std::ostringstream svg;
    svg << "<?xml version='1.0' encoding='UTF-8'?>\n<svg xmlns='http://www.w3.org/2000/svg' width='" << width
        << "' height='" << height << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
        << "fill='white'/>\n<text x='" << width / 2 << "' y='20' text-anchor='middle' font-size='15'>"
        << escaped (title) << "</text>\n";
    for (std::size_t k = 0; k < panels.size (); ++k)
      draw_panel (svg, panels[k], panel_width * static_cast<double> (k), title_height);
    svg << "</svg>\n";
    return svg.str ();
  }
} // namespace spall::io
