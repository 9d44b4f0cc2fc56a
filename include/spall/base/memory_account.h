#pragma once

#include <string>
#include <utility>
#include <vector>

namespace spall::base
{
  /**
   * The bytes that named arrays hold (their capacity, not their size: what the
   * process pays), listed in the order they were added, for the summary's memory
   * account ([perf]). Each rank lists the same names in the same order, so that the
   * entries can be summed over the ranks one by one.
   */
  class MemoryAccount
  {
  public:
    template <typename T>
    void
    add (const std::string &name, const std::vector<T> &array)
    {
      add_bytes (name, static_cast<double> (array.capacity () * sizeof (T)));
    }

    void add_bytes (const std::string &name, const double bytes) { items.emplace_back (name, bytes); }

    const std::vector<std::pair<std::string, double>> &entries () const { return items; }

    double
    total () const
    {
      double bytes = 0.;
      for (const auto &[name, b] : items)
        bytes += b;
      return bytes;
    }

  private:
    std::vector<std::pair<std::string, double>> items;
  };
} // namespace spall::base
