#include <spall/io/file_text.h>
#include <spall/io/json_reader.h>

#include <cctype>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace spall::io
{
  namespace
  {
    /** A recursive-descent reader of one JSON text into a FlatJson. */
    class JsonParser
    {
    public:
      JsonParser (const std::string &text, const std::string &origin) : text (text), origin (origin) {}

      FlatJson
      parse ()
      {
        value ("");
        skip_blanks ();
        if (at < text.size ())
          fail ("text after the end of the document");
        return flat;
      }

    private:
      const std::string &text, &origin;
      std::size_t at = 0;
      FlatJson flat;

      [[noreturn]] void
      fail (const std::string &what) const
      {
        throw std::runtime_error (origin + ": not valid JSON at character " + std::to_string (at) + ": " + what);
      }

      void
      skip_blanks ()
      {
        while (at < text.size () && std::isspace (static_cast<unsigned char> (text[at])))
          ++at;
      }

      bool
      take (const char c)
      {
        skip_blanks ();
        if (at < text.size () && text[at] == c)
          {
            ++at;
            return true;
          }
        return false;
      }

      void
      expect (const char c)
      {
        if (!take (c))
          fail (std::string ("expected '") + c + "'");
      }

      static std::string
      child_path (const std::string &path, const std::string &key)
      {
        return path.empty () ? key : path + "/" + key;
      }

      void
      value (const std::string &path)
      {
        skip_blanks ();
        if (at >= text.size ())
          fail ("unexpected end");
        const char c = text[at];
        if (c == '{')
          object (path);
        else if (c == '[')
          array (path);
        else if (c == '"')
          flat.strings[path] = string ();
        else if (text.compare (at, 4, "true") == 0 || text.compare (at, 5, "false") == 0)
          {
            const bool yes = c == 't';
            at += yes ? 4 : 5;
            flat.numbers[path] = yes ? 1. : 0.;
          }
        else if (text.compare (at, 4, "null") == 0)
          {
            at += 4; // spall writes NaN and infinities as null
            flat.numbers[path] = std::numeric_limits<double>::quiet_NaN ();
          }
        else
          flat.numbers[path] = number ();
      }

      void
      object (const std::string &path)
      {
        expect ('{');
        if (take ('}'))
          return;
        do
          {
            skip_blanks ();
            const std::string key = string ();
            expect (':');
            value (child_path (path, key));
          }
        while (take (','));
        expect ('}');
      }

      void
      array (const std::string &path)
      {
        expect ('[');
        if (take (']'))
          return;
        std::size_t index = 0;
        do
          value (child_path (path, std::to_string (index++)));
        while (take (','));
        expect (']');
      }

      std::string
      string ()
      {
        if (at >= text.size () || text[at] != '"')
          fail ("expected a string");
        std::string result;
        for (++at; at < text.size () && text[at] != '"'; ++at)
          {
            if (text[at] != '\\')
              {
                result += text[at];
                continue;
              }
            if (++at >= text.size ())
              break;
            const char e = text[at];
            result += e == 'n' ? '\n' : e == 't' ? '\t' : e == 'r' ? '\r' : e; // \u escapes stay as 'u'
          }
        if (at >= text.size ())
          fail ("unterminated string");
        ++at;
        return result;
      }

      double
      number ()
      {
        const char *begin = text.c_str () + at;
        char *end = nullptr;
        const double x = std::strtod (begin, &end);
        if (end == begin)
          fail ("expected a value");
        at += static_cast<std::size_t> (end - begin);
        return x;
      }
    };
  } // namespace

  FlatJson
  parse_json (const std::string &text, const std::string &origin)
  {
    return JsonParser (text, origin).parse ();
  }

  FlatJson
  read_json (const std::string &filename)
  {
    std::string text;
    if (!read_file (filename, text))
      throw std::runtime_error ("cannot read '" + filename + "'");
    return parse_json (text, filename);
  }
} // namespace spall::io
