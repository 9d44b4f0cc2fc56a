#pragma once

#include <spall/io/history_writer.h>
#include <spall/io/json_reader.h>

#include <string>

namespace spall::study
{
  /**
   * One result a study tabulates, as the user writes it after --result:
   *
   *     [LABEL =] [-]REDUCTION(ARGUMENT) [* FACTOR]
   *
   * REDUCTION is `summary` (ARGUMENT a key path of summary.json, "energy/balance
   * error"), or max, min, absmax, final, integral (over time) of the history.csv
   * column ARGUMENT. E.g. "peak stress = -min(dem: Wall 2 force z) * 7.0736e-4".
   */
  struct ResultSpec
  {
    enum class Reduction
    {
      summary,
      max,
      min,
      absmax,
      final,
      integral
    };

    std::string label, argument;
    Reduction reduction = Reduction::summary;
    /** Sign and factor applied to the reduced value. */
    double factor = 1.;

    /** Throws base::InputError naming --result and the grammar. */
    static ResultSpec parse (const std::string &text);

    bool needs_history () const { return reduction != Reduction::summary; }

    /**
     * Its value for a run with @p summary and @p history (empty if not needed); throws
     * base::InputError if the key or column is absent (with the closest name).
     */
    double evaluate (const io::FlatJson &summary, const io::History &history) const;
  };
} // namespace spall::study
