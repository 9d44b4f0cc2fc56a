#include <spall/io/json_writer.h>

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iterator>
#include <locale>
#include <sstream>

namespace spall::io
{
  namespace
  {
    std::string
    quoted (const std::string &text)
    {
      std::string out = "\"";
      for (const char c : text)
        switch (c)
          {
          case '"': out += "\\\""; break;
          case '\\': out += "\\\\"; break;
          case '\b': out += "\\b"; break;
          case '\f': out += "\\f"; break;
          case '\n': out += "\\n"; break;
          case '\r': out += "\\r"; break;
          case '\t': out += "\\t"; break;
          default:
            if (static_cast<unsigned char> (c) < 0x20)
              {
                char escaped[8];
                std::snprintf (escaped, sizeof (escaped), "\\u%04x",
                               static_cast<unsigned int> (static_cast<unsigned char> (c)));
                out += escaped;
              }
            else
              out += c; // UTF-8 bytes pass through: JSON text is UTF-8
          }
      return out + "\"";
    }

    /** JSON has no NaN or infinity: null is what readers (Python's json too) accept. */
    std::string
    number (const double x)
    {
      if (!std::isfinite (x))
        return "null";
      std::ostringstream out;
      out.imbue (std::locale::classic ());
      out << std::setprecision (17) << x;
      return out.str ();
    }
  } // namespace

  JsonObject::Entry *
  JsonObject::find (const std::string &key)
  {
    for (Entry &entry : entries)
      if (entry.key == key)
        return &entry;
    return nullptr;
  }

  const JsonObject &
  JsonObject::child_at (const std::size_t index) const
  {
    return *std::next (children.begin (), static_cast<std::ptrdiff_t> (index));
  }

  void
  JsonObject::set (const std::string &key, const double value)
  {
    if (Entry *entry = find (key))
      entry->value = value;
    else
      entries.push_back ({key, value});
  }

  void
  JsonObject::set (const std::string &key, const std::string &value)
  {
    if (Entry *entry = find (key))
      entry->value = value;
    else
      entries.push_back ({key, value});
  }

  void
  JsonObject::set (const std::string &key, const bool value)
  {
    if (Entry *entry = find (key))
      entry->value = value;
    else
      entries.push_back ({key, value});
  }

  JsonObject &
  JsonObject::child (const std::string &key)
  {
    Entry *entry = find (key);
    if (entry != nullptr && std::holds_alternative<std::size_t> (entry->value))
      return *std::next (children.begin (),
                         static_cast<std::ptrdiff_t> (std::get<std::size_t> (entry->value)));
    // A key that held a scalar becomes an object, in place, as set() would replace it.
    children.emplace_back ();
    const std::size_t index = children.size () - 1;
    if (entry != nullptr)
      entry->value = index;
    else
      entries.push_back ({key, index});
    return children.back ();
  }

  /** @p indent is the nesting depth of this object; each level indents by 2 spaces. */
  std::string
  JsonObject::to_string (const unsigned int indent) const
  {
    if (entries.empty ())
      return "{}";
    const std::string inner (2 * (indent + 1), ' ');
    std::string out = "{\n";
    for (std::size_t i = 0; i < entries.size (); ++i)
      {
        const Entry &entry = entries[i];
        out += inner + quoted (entry.key) + ": ";
        if (const double *x = std::get_if<double> (&entry.value))
          out += number (*x);
        else if (const std::string *s = std::get_if<std::string> (&entry.value))
          out += quoted (*s);
        else if (const bool *b = std::get_if<bool> (&entry.value))
          out += *b ? "true" : "false";
        else
          out += child_at (std::get<std::size_t> (entry.value)).to_string (indent + 1);
        out += i + 1 < entries.size () ? ",\n" : "\n";
      }
    return out + std::string (2 * indent, ' ') + "}";
  }
} // namespace spall::io
