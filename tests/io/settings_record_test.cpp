#include <gtest/gtest.h>

#include <udil/io/settings_record.hpp>

#include <optional>
#include <string>
#include <vector>

namespace {

enum class Colour { red, green = 7 };

struct Inner {
  double rate = 0.05;
  void record(udil::SettingsRecord& r) const { r.add("rate", rate); }
};

TEST(SettingsRecord, WritesValuesExactlyAndReadsThemBack) {
  udil::SettingsRecord r;
  r.add("third", 1.0 / 3.0);
  r.add("price", 0.05);
  r.add("flag", true);
  r.add("count", std::uint64_t{1'000'000});
  r.add("colour", Colour::green);
  r.add("unset", std::optional<double>{});
  r.add("set", std::optional<double>{0.25});
  r.add("widths", std::vector<long>{64, 64});
  r.add_group("inner.", Inner{});
  EXPECT_EQ(r.text(),
            "third = 0.3333333333333333\nprice = 0.05\nflag = true\ncount = 1000000\n"
            "colour = 7\nunset = unset\nset = 0.25\nwidths = 64,64\ninner.rate = 0.05\n");
  const auto back = udil::SettingsRecord::parse(r.text(), "test");
  EXPECT_EQ(back.entries(), r.entries());
  EXPECT_TRUE(back.differences(r).empty());
}

TEST(SettingsRecord, ListsEveryChangedAddedAndDroppedSetting) {
  udil::SettingsRecord before, now;
  before.add("a", 1);
  before.add("b", 0.01);
  before.add("gone", false);
  now.add("a", 1);
  now.add("b", 0.05);
  now.add("new", 2);
  EXPECT_EQ(before.differences(now),
            (std::vector<std::string>{"b: 0.01 before, 0.05 now", "gone: false before, absent now",
                                      "new: absent before, 2 now"}));
}

TEST(SettingsRecord, MalformedTextIsAFileErrorWithItsLine) {
  try {
    udil::SettingsRecord::parse("a = 1\nno equals sign\n", "run.ckpt");
    FAIL() << "parsed";
  } catch (const udil::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("run.ckpt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

}  // namespace
