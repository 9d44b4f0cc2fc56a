#include <spall/parallel/traffic.h>

namespace spall::parallel
{
  Traffic &
  traffic ()
  {
    static Traffic counters;
    return counters;
  }
} // namespace spall::parallel
