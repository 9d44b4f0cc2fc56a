#pragma once

#include <list>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace spall::io
{
  /**
   * A tiny JSON document for summary.json: nested objects of numbers, strings and
   * booleans. Keys keep insertion order.
   */
  class JsonObject
  {
  public:
    void set (const std::string &key, double value);
    void set (const std::string &key, const std::string &value);
    void set (const std::string &key, const char *value) { set (key, std::string (value)); }
    void set (const std::string &key, bool value);
    /** Returns the child object @p key, created empty on first use. */
    JsonObject &child (const std::string &key);

    /** Pretty-printed JSON text. */
    std::string to_string (unsigned int indent = 0) const;

  private:
    struct Entry
    {
      std::string key;
      std::variant<double, std::string, bool, std::size_t> value; // size_t: index in children
    };
    std::vector<Entry> entries;
    /** A list, not a vector: child() hands out references that must survive later
        insertions (and std::list, unlike std::deque, may hold an incomplete type). */
    std::list<JsonObject> children;

    Entry *find (const std::string &key);
    const JsonObject &child_at (std::size_t index) const;
  };
} // namespace spall::io
