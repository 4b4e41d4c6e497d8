// The bench panel's CSV reader: header, rows, quoted fields with commas and quotes.
#include <gtest/gtest.h>

#include "ui/bench_job.h"

TEST(BenchCsv, QuotedFieldsAndRows) {
  penumbra::ui::CsvTable t = penumbra::ui::parseCsv(
      "scene,method,params\nboxes,lam,\"N=64 size=512\"\nboxes,\"a,b\",\"say \"\"hi\"\"\"\r\n");
  ASSERT_EQ(t.header.size(), 3u);
  EXPECT_EQ(t.header[2], "params");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][2], "N=64 size=512");
  EXPECT_EQ(t.rows[1][1], "a,b");
  EXPECT_EQ(t.rows[1][2], "say \"hi\"");
  EXPECT_TRUE(penumbra::ui::parseCsv("").header.empty());
}
