// The checkpoint archive: what is written is read back exactly, and a damaged or foreign
// file is refused with a message naming it.
#include <spall/base/exceptions.h>
#include <spall/base/vec3.h>
#include <spall/io/archive.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
  using spall::io::ArchiveReader;
  using spall::io::ArchiveWriter;

  std::string
  sample ()
  {
    ArchiveWriter out;
    out.section ("part");
    out.put (std::uint64_t (12345678901234ULL));
    out.put (std::nextafter (0.1, 1.));
    out.put (std::vector<spall::base::Vec3>{{1., 2., 3.}, {-0., 1e-300, std::numeric_limits<double>::infinity ()}});
    out.put (std::string ("name with spaces"));
    out.put (std::vector<double>{});
    return out.bytes ();
  }

  TEST (Archive, RoundTripIsExact)
  {
    ArchiveReader in (sample (), "sample.bin");
    in.section ("part");
    std::uint64_t n = 0;
    double x = 0.;
    std::vector<spall::base::Vec3> v;
    std::string s;
    std::vector<double> empty = {1.};
    in.get (n);
    in.get (x);
    in.get (v);
    in.get (s);
    in.get (empty);
    EXPECT_EQ (n, 12345678901234ULL);
    EXPECT_EQ (x, std::nextafter (0.1, 1.));
    ASSERT_EQ (v.size (), 2u);
    EXPECT_EQ (v[1].y, 1e-300);
    EXPECT_TRUE (std::signbit (v[1].x));
    EXPECT_EQ (v[1].z, std::numeric_limits<double>::infinity ());
    EXPECT_EQ (s, "name with spaces");
    EXPECT_TRUE (empty.empty ());
    EXPECT_TRUE (in.at_end ());
  }

  TEST (Archive, WrongSectionIsNamed)
  {
    ArchiveReader in (sample (), "sample.bin");
    try
      {
        in.section ("solid");
        FAIL ();
      }
    catch (const spall::base::InputError &e)
      {
        const std::string m = e.what ();
        EXPECT_NE (m.find ("sample.bin"), std::string::npos) << m;
        EXPECT_NE (m.find ("expected its 'solid' part, found 'part'"), std::string::npos) << m;
      }
  }

  TEST (Archive, TruncatedFileIsRefusedAtEveryLength)
  {
    const std::string bytes = sample ();
    for (std::size_t length = 0; length < bytes.size (); ++length)
      {
        ArchiveReader in (bytes.substr (0, length), "cut.bin");
        try
          {
            in.section ("part");
            std::uint64_t n;
            double x;
            std::vector<spall::base::Vec3> v;
            std::string s;
            std::vector<double> e;
            in.get (n);
            in.get (x);
            in.get (v);
            in.get (s);
            in.get (e);
            FAIL () << "read " << length << " of " << bytes.size () << " bytes without complaint";
          }
        catch (const spall::base::InputError &e)
          {
            EXPECT_NE (std::string (e.what ()).find ("cut.bin"), std::string::npos);
          }
      }
  }
} // namespace
