// The summary keys and the CSV form of a metrics table.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "metrics/MetricsTable.h"
#include "metrics/SplatMetrics.h"

namespace splat::metrics {
namespace {

// `liquid` and `mushy` particles in the deposit (of 20), plus `ejecta_unsolid` in frozen ejecta.
MetricsRow row(double t, double D, int liquid, int mushy, double ejected, bool splashed,
               int ejecta_unsolid = 0) {
  MetricsRow r;
  r.deposit = 20;
  r.depositUnsolid = static_cast<std::size_t>(liquid + mushy);
  liquid += ejecta_unsolid;
  r.time = t;
  r.footprint.effectiveDiameter = D;
  r.flatteningRatio = D / 10.0;
  r.footprint.aspectRatio = 1.25;
  r.phases.liquidCount = static_cast<std::size_t>(liquid);
  r.phases.mushyCount = static_cast<std::size_t>(mushy);
  r.fragments.ejectedMassFraction = ejected;
  r.fragments.splashed = splashed;
  r.fragments.ejecta = splashed ? 2 : 0;
  r.front.mean = std::numeric_limits<double>::quiet_NaN();
  return r;
}

MetricsTable tableOf(const std::vector<MetricsRow>& rows) {
  MetricsTable t;
  t.names = metricsColumnNames();
  for (const auto& r : rows) {
    std::vector<double> v;
    for (const auto& c : metricsColumns(r)) v.push_back(c.second);
    t.rows.push_back(v);
  }
  return t;
}

TEST(MetricsTable, SummaryHasTheRequiredKeysAndValues) {
  const MetricsTable t = tableOf({row(0.0, 10, 5, 0, 0.0, false), row(1e-5, 14, 2, 3, 0.03, true),
                                  row(2e-5, 12, 0, 0, 0.005, false), row(3e-5, 12, 0, 0, 0.005, false)});
  const nlohmann::json s = summarize(t);
  for (const char* key : {"flattening_ratio_final", "flattening_ratio_max", "aspect_ratio_final", "splashed",
                          "ejected_mass_fraction", "fragments", "solidification_time", "front_height_final"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_DOUBLE_EQ(s["flattening_ratio_final"].get<double>(), 1.2);
  EXPECT_DOUBLE_EQ(s["flattening_ratio_max"].get<double>(), 1.4);
  EXPECT_TRUE(s["splashed"].get<bool>());  // splashed at some frame
  EXPECT_DOUBLE_EQ(s["ejected_mass_fraction"].get<double>(), 0.005);
  EXPECT_DOUBLE_EQ(s["ejected_mass_fraction_max"].get<double>(), 0.03);
  EXPECT_DOUBLE_EQ(s["solidification_time"].get<double>(), 2e-5);
  EXPECT_TRUE(s["front_height_final"].is_null());
}

// A drop over the substrate, not ejecta and not on it, stays mushy after the splat froze: the deposit
// solidifies when it does, the splat on the substrate when its own particles are solid.
TEST(MetricsTable, SplatSolidificationTimeDoesNotWaitForDropsInFlight) {
  std::vector<MetricsRow> rows{row(0.0, 10, 5, 0, 0.0, false), row(1e-5, 12, 0, 2, 0.0, false),
                               row(2e-5, 12, 0, 2, 0.0, false), row(3e-5, 12, 0, 0, 0.0, false)};
  for (auto& r : rows) r.splat = 18, r.splatUnsolid = r.depositUnsolid > 2 ? r.depositUnsolid - 2 : 0;
  const nlohmann::json s = summarize(tableOf(rows));
  EXPECT_DOUBLE_EQ(s["solidification_time"].get<double>(), 3e-5);
  EXPECT_DOUBLE_EQ(s["splat_solidification_time"].get<double>(), 1e-5);
  rows.back().splatUnsolid = 1;
  for (auto& r : rows) r.splatUnsolid = std::max<std::size_t>(r.splatUnsolid, 1);
  const nlohmann::json open = summarize(tableOf(rows));
  EXPECT_TRUE(open["splat_solidification_time"].is_null());
  EXPECT_NE(open["null_reasons"]["splat_solidification_time"].get<std::string>().find("1 of its 18"),
            std::string::npos)
      << open["null_reasons"];
}

TEST(MetricsTable, SolidificationTimeIsNullWhenLiquidRemains) {
  const nlohmann::json s =
      summarize(tableOf({row(0.0, 10, 5, 0, 0.0, false), row(1e-5, 12, 0, 1, 0.0, false)}));
  EXPECT_TRUE(s["solidification_time"].is_null());
  EXPECT_FALSE(s["splashed"].get<bool>());
}

// The reference run's case: the splat froze, frozen liquid ejecta remain (the solver stops them).
TEST(MetricsTable, SolidificationTimeIsTheSplatsNotTheEjectas) {
  const nlohmann::json s =
      summarize(tableOf({row(0.0, 10, 5, 0, 0.0, false, 3), row(1e-5, 12, 0, 1, 0.2, true, 3),
                         row(2e-5, 12, 0, 0, 0.2, true, 3), row(3e-5, 12, 0, 0, 0.2, true, 0)}));
  EXPECT_DOUBLE_EQ(s["solidification_time"].get<double>(), 2e-5);
  EXPECT_DOUBLE_EQ(s["droplet_solidification_time"].get<double>(), 3e-5);
  const nlohmann::json never = summarize(tableOf({row(0.0, 10, 0, 0, 0.2, true, 3)}));
  EXPECT_DOUBLE_EQ(never["solidification_time"].get<double>(), 0.0);
  EXPECT_TRUE(never["droplet_solidification_time"].is_null());
  MetricsRow empty = row(0.0, 10, 0, 0, 1.0, true, 3);
  empty.deposit = 0;  // nothing deposited: no splat to solidify
  EXPECT_TRUE(summarize(tableOf({empty}))["solidification_time"].is_null());
}

// Every value says what it was computed on, and every null value why it is null (issue 14, item 2).
TEST(MetricsTable, EveryValueHasABasisAndEveryNullAReason) {
  const nlohmann::json liquid =
      summarize(tableOf({row(0.0, 10, 5, 0, 0.0, false, 3), row(1e-5, 12, 0, 1, 0.2, true, 3)}));
  for (const auto& [key, value] : liquid.items()) {
    if (key == "basis" || key == "null_reasons" || key == "frames" || key == "time_final") continue;
    EXPECT_TRUE(liquid["basis"].contains(key)) << key << " has no basis";
    EXPECT_EQ(value.is_null(), liquid["null_reasons"].contains(key)) << key;
  }
  EXPECT_NE(liquid["basis"]["solidification_time"].get<std::string>().find("Ejected"), std::string::npos);
  EXPECT_NE(liquid["basis"]["front_height_final"].get<std::string>().find("deposit"), std::string::npos);
  const std::string why = liquid["null_reasons"]["solidification_time"];
  EXPECT_NE(why.find("still has 1 of its 20 particles liquid or mushy"), std::string::npos) << why;
  MetricsRow empty = row(0.0, 10, 0, 0, 1.0, true, 3);
  empty.deposit = 0;
  EXPECT_NE(summarize(tableOf({empty}))["null_reasons"]["solidification_time"].get<std::string>().find(
                "nothing is deposited"),
            std::string::npos);
}

TEST(MetricsTable, CsvHasTheHeaderAndEmptyFieldsForNaN) {
  std::ostringstream out;
  writeCsv(tableOf({row(0.5, 10, 5, 0, 0.0, false)}), out);
  std::istringstream in(out.str());
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  EXPECT_EQ(header.rfind("Time,Step,EffectiveDiameter,FlatteningRatio,", 0), 0u);
  EXPECT_EQ(line.rfind("0.5,0,10,1,", 0), 0u);
  EXPECT_NE(line.find(",,"), std::string::npos);  // NaN front heights
  EXPECT_THROW(summarize(MetricsTable{}), std::invalid_argument);
}

}  // namespace
}  // namespace splat::metrics
