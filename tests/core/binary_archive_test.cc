// Checkpoint records: values come back bit for bit; a truncated, foreign or
// differently laid out file is refused with its name and the record.
#include "solver/io/binary_archive.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

namespace
{
  namespace fs = std::filesystem;
  using solver::io::ArchiveError;
  using solver::io::BinaryReader;
  using solver::io::BinaryWriter;

  fs::path
  scratch(const std::string &name)
  {
    const fs::path folder = fs::temp_directory_path() / "heartloop_archive";
    fs::create_directories(folder);
    return folder / name;
  }

  void
  write_sample(const fs::path &file)
  {
    BinaryWriter writer(file);
    writer.put("time", 0.1 + 0.2); // not representable in decimal
    writer.put("values", std::vector<double>{1.0 / 3, -0.0, 1e-310, M_PI});
    writer.put("pair", std::array<double, 2>{{2.5, -7}});
    writer.put("label", std::string("step_000042"));
    writer.put("empty", std::vector<double>());
    writer.commit();
  }

  TEST(BinaryArchive, GivesBackExactlyWhatWasWritten)
  {
    const fs::path file = scratch("round_trip.bin");
    write_sample(file);
    BinaryReader          reader(file);
    double                time = 0;
    std::vector<double>   values, empty{1.0};
    std::array<double, 2> pair{};
    std::string           label;
    reader.get("time", time);
    reader.get("values", values, 4);
    reader.get("pair", pair);
    reader.get("label", label);
    reader.get("empty", empty);
    EXPECT_EQ(time, 0.1 + 0.2);
    EXPECT_EQ(values[0], 1.0 / 3);
    EXPECT_TRUE(std::signbit(values[1]));
    EXPECT_EQ(values[2], 1e-310); // subnormal
    EXPECT_EQ(values[3], M_PI);
    EXPECT_EQ(pair[1], -7);
    EXPECT_EQ(label, "step_000042");
    EXPECT_TRUE(empty.empty());
  }

  TEST(BinaryArchive, NothingAppearsBeforeCommit)
  {
    const fs::path file = scratch("uncommitted.bin");
    fs::remove(file);
    {
      BinaryWriter writer(file);
      writer.put("time", 1.0);
    } // destroyed without commit(): a run killed while writing
    EXPECT_FALSE(fs::exists(file));
  }

  TEST(BinaryArchive, RefusesTruncatedForeignAndOtherLayouts)
  {
    const fs::path file = scratch("sample.bin");
    write_sample(file);
    const auto message = [](const std::function<void()> &read) {
      try
        {
          read();
        }
      catch (const ArchiveError &error)
        {
          return std::string(error.what());
        }
      return std::string("no error");
    };

    // Truncated in the middle of "values".
    const fs::path truncated = scratch("truncated.bin");
    fs::copy_file(file, truncated, fs::copy_options::overwrite_existing);
    fs::resize_file(truncated, 8 + 4 + 4 + 8 + 8 + 4 + 6 + 8 + 12);
    EXPECT_NE(message([&]() {
                BinaryReader        reader(truncated);
                double              time;
                std::vector<double> values;
                reader.get("time", time);
                reader.get("values", values);
              }).find("truncated.bin: record 'values' is truncated"),
              std::string::npos);

    // A damaged size field (found by tests/fuzz/fuzz_checkpoint_record.cc:
    // 2^59 doubles were allocated before the read failed): refused from
    // the bytes left in the file, nothing allocated.
    const fs::path huge = scratch("huge.bin");
    fs::copy_file(file, huge, fs::copy_options::overwrite_existing);
    {
      std::fstream patch(huge, std::ios::in | std::ios::out | std::ios::binary);
      const std::uint64_t size = std::uint64_t(1) << 62;
      patch.seekp(8 + 4 + 4 + 8 + 8 + 4 + 6); // the size of "values"
      patch.write(reinterpret_cast<const char *>(&size), sizeof size);
    }
    EXPECT_NE(message([&]() {
                BinaryReader        reader(huge);
                double              time;
                std::vector<double> values;
                reader.get("time", time);
                reader.get("values", values);
              })
                .find("huge.bin: record 'values' is truncated (it declares "
                      "4611686018427387904 bytes, 109 are left"),
              std::string::npos);

    // Not a checkpoint at all.
    const fs::path foreign = scratch("foreign.bin");
    std::ofstream(foreign) << "# vtk DataFile Version 3.0\n";
    EXPECT_NE(message([&]() {
                BinaryReader reader(foreign);
              }).find("foreign.bin: not a heartloop checkpoint file"),
              std::string::npos);

    // Another record where one was expected, and another size.
    EXPECT_NE(message([&]() {
                BinaryReader reader(file);
                double       time;
                reader.get("t", time);
              }).find("record 'time' where 't' was expected"),
              std::string::npos);
    EXPECT_NE(message([&]() {
                BinaryReader        reader(file);
                double              time;
                std::vector<double> values;
                reader.get("time", time);
                reader.get("values", values, 5);
              }).find("record 'values' has 32 bytes, 40 expected"),
              std::string::npos);
  }
} // namespace
