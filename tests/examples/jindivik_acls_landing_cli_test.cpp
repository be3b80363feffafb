// The landing program (examples/jindivik_acls_landing) through its command line, as a user runs
// it: every refused input exits 1 with one message that starts with the program's name once and
// names the option or the file and key; a data file's unknown key is refused with the nearest
// known one; outputs that cannot be written are refused before the run; and four real
// landings check the exit codes 0 (within every limit), 2 (a limit exceeded) and 3 (no
// touchdown within t_max: the summary says "none", never "nan"; a run that fails: its CSV and
// PNG still hold the run to its end).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct result {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quote(const std::string& a) {
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs the program with `args` in a scratch directory; its exit code, stdout and stderr.
result run(const std::vector<std::string>& args) {
  const fs::path dir = fs::path(::testing::TempDir()) / "landing_cli";
  fs::create_directories(dir);
  std::string cmd = "cd " + quote(dir.string()) + " && " + quote(JINDIVIK_ACLS_LANDING_EXE);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " > out.txt 2> err.txt";
  const int status = std::system(cmd.c_str());
  result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp((dir / "out.txt").string());
  r.err = slurp((dir / "err.txt").string());
  return r;
}

/// A copy of a data file with `edit` applied, written to the scratch directory; its path.
std::string edited(const char* source, const std::string& name, const std::function<void(json&)>& edit) {
  std::ifstream in(source);
  json d = json::parse(in, nullptr, true, /*ignore_comments=*/true);
  edit(d);
  const fs::path path = fs::path(::testing::TempDir()) / ("landing_cli_" + name + ".json");
  std::ofstream(path) << d.dump(1);
  return path.string();
}

/// Exit 1, nothing run, one line on stderr: the program's name once, then `want`.
void expect_refused(const std::vector<std::string>& args, const std::string& want) {
  const auto r = run(args);
  std::string line;
  for (const auto& a : args) line += a + " ";
  EXPECT_EQ(r.code, 1) << line << r.err;
  EXPECT_EQ(r.err.rfind("jindivik_acls_landing: ", 0), 0u) << line << r.err;
  EXPECT_EQ(r.err.find("jindivik_acls_landing: jindivik_acls_landing"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(want), std::string::npos) << line << "\n  wanted: " << want << "\n  got:    " << r.err;
  EXPECT_EQ(r.out.find("LANDING SUMMARY"), std::string::npos) << line;
}

TEST(JindivikAclsLandingCli, OptionsAreDecimalWholeOnceAndComplete) {
  expect_refused({"--sink-rate", "0x10"}, "option --sink-rate: '0x10' is not a decimal number");
  expect_refused({"--sink-rate", "inf"}, "option --sink-rate: 'inf' is not a decimal number");
  expect_refused({"--seed", "1.5"}, "option --seed: '1.5' is not a whole number");
  expect_refused({"--seed", "2147483648"}, "option --seed: '2147483648' is outside [1, 2147483647]");
  expect_refused({"--seed", "1e10"}, "option --seed: '1e10' is not a whole number");
  expect_refused({"--weight", "--sink-rate", "8"}, "option --weight: its value is missing (the next word is the option --sink-rate)");
  expect_refused({"--weight"}, "option --weight: its value is missing");
  expect_refused({"--weight", "3000", "--weight", "3100"}, "option --weight is given twice ('3000' and '3100')");
  expect_refused({"--sink-rat", "8"}, "unknown option '--sink-rat' (did you mean --sink-rate?)");
  expect_refused({"--weight", "10000"}, "run option weight = 10000: must be in [2400, 3650] lb");
  expect_refused({"--arrestment", "yes"}, "option --arrestment: 'yes' must be on or off");
}

TEST(JindivikAclsLandingCli, OutputsAreCheckedBeforeTheRun) {
  expect_refused({"--output", ""}, "option --output: the prefix is empty");
  const std::string dir = ::testing::TempDir();
  expect_refused({"--output", dir + "/"}, "is a directory: give a file name in it");
  expect_refused({"--output", dir}, "is a directory: give a file name in it");
  expect_refused({"--output", dir + "/no/such/dir/landing"}, "option --output: cannot write '" + dir +
                                                                  "/no/such/dir/landing.csv': No such file or directory");
  expect_refused({"--data", dir}, "is a directory, not a JSON file");
}

TEST(JindivikAclsLandingCli, DataFilesRefuseWhatTheyCannotUse) {
  auto acls = [](const std::string& name, const std::function<void(json&)>& edit) {
    return std::vector<std::string>{"--data", edited(JINDIVIK_ACLS_DATA, name, edit)};
  };
  auto rename = [](json& section, const std::string& from, const std::string& to) {
    section[to] = section[from];
    section.erase(from);
  };
  expect_refused(acls("sink_rat", [&](json& d) { rename(d["run"], "sink_rate", "sink_rat"); }),
                 "landing_cli_sink_rat.json': run.sink_rate: the entry is missing");
  expect_refused(acls("extra_key", [](json& d) { d["run"]["sink_rat"] = d["run"]["sink_rate"]; }),
                 "landing_cli_extra_key.json': run.sink_rat: unknown key (did you mean \"sink_rate\"?)");
  expect_refused(acls("film_gapp", [](json& d) { d["trunk"]["film_gapp"] = d["trunk"]["film_gap"]; }),
                 "': trunk.film_gapp: unknown key (did you mean \"film_gap\"?)");
  expect_refused(acls("top", [](json& d) { d["limit"] = d["limits"]; }), "': limit: unknown key (did you mean \"limits\"?)");
  expect_refused(acls("parameter_name", [&](json& d) { rename(d["parameters"], "duct.length", "duct.lenght"); }),
                 "landing_cli_parameter_name.json': parameters.duct.lenght: the model has no parameter named "
                 "'duct.lenght' (did you mean 'duct.length'?)");
  expect_refused(acls("unit_typo", [](json& d) { d["run"]["weight"]["unti"] = "lb"; }),
                 "': run.weight.unti: unknown key (did you mean \"unit\"?)");
  expect_refused(acls("table_member", [](json& d) { d["tables"]["eng.bleed_p_table"]["ff"] = json::array({1}); }),
                 "': tables.eng.bleed_p_table.ff: unknown key (did you mean \"f\"?)");
  expect_refused(acls("string_section", [](json& d) { d["run"] = "fast"; }),
                 "': run: expected an object of entries, found string \"fast\"");
  expect_refused(acls("array_file", [](json& d) { d = json::array({1, 2}); }), "': expected an object, found array");
  expect_refused(acls("fraction", [](json& d) { d["trunk"]["side_elements"]["value"] = 3.7; }),
                 "': trunk.side_elements.value: 3.7 is not a whole number");
  expect_refused(acls("zero_elements", [](json& d) { d["trunk"]["side_elements"]["value"] = 0; }),
                 "': trunk.side_elements.value: 0 is outside [1, 2147483647]");
  expect_refused(acls("big_seed", [](json& d) { d["run"]["seed"]["value"] = 2147483648LL; }),
                 "': run.seed.value: 2147483648 is outside [-2147483648, 2147483647]");
  expect_refused(acls("pitch_limits", [](json& d) { d["limits"]["pitch_min"]["value"] = 20; }),
                 "': limits.pitch_min = 20 must be below limits.pitch_max = 14 (deg)");
  expect_refused({"--flight-data", edited(JINDIVIK_DATA, "flight", [&](json& d) {
                    rename(d["flight_condition"], "airspeed", "airsped");
                  })},
                 "landing_cli_flight.json': flight_condition.airspeed: the entry is missing");
  expect_refused({"--flight-data", edited(JINDIVIK_DATA, "flight_extra", [](json& d) {
                    d["tables"]["eng.thrust_tabel"] = d["tables"]["eng.thrust_table"];
                  })},
                 "': tables.eng.thrust_tabel: unknown key (did you mean \"eng.thrust_table\"?)");
}

/// The limits widened past anything the landing reaches, or one set to `value`.
std::string with_limit(const std::string& name, const std::string& key, double value, double t_max = 0) {
  return edited(JINDIVIK_ACLS_DATA, name, [&](json& d) {
    for (const char* k : {"trunk_pressure", "load_factor", "roll", "pitch_max"}) d["limits"][k]["value"] = 1e4;
    d["limits"]["pitch_min"]["value"] = -1e4;
    if (!key.empty()) d["limits"][key]["value"] = value;
    if (t_max > 0) d["run"]["t_max"]["value"] = t_max;
  });
}

// Four landings of about a second each; the exit code follows the summary.
TEST(JindivikAclsLandingCli, ExitCodesFollowTheOutcome) {
  const std::string dir = ::testing::TempDir();
  {
    const auto r = run({"--data", with_limit("wide", "", 0), "--output", dir + "/wide"});
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("limits              none exceeded"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(dir + "/wide.csv"));
    EXPECT_TRUE(fs::exists(dir + "/wide.png"));
  }
  {
    const auto r = run({"--data", with_limit("nz", "load_factor", 0.5), "--output", dir + "/nz"});
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_NE(r.out.find("LIMIT EXCEEDED      load factor "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" > 0.5 g"), std::string::npos) << r.out;
  }
  {
    // 10 s of a 20 s approach: no touchdown, so no landing, and nothing that did not happen is a number
    const auto r = run({"--data", with_limit("short", "", 0, 10), "--output", dir + "/short"});
    EXPECT_EQ(r.code, 3) << r.out << r.err;
    EXPECT_NE(r.out.find("NO LANDING          no touchdown"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("NO LANDING          no stop within t_max"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("touchdown at        none"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
    const std::string csv = slurp(dir + "/short.csv");
    EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 900) << "0.01 s rows over 10 s";
  }
  {
    // A touchdown beyond the reserve sink rate (13 ft/s approach at 3,600 lb and 190 ft/s, a
    // corner of landing_dispersion's box: about 14 ft/s at contact) bottoms the trunk: TK's
    // hard-structure contact takes the load, the run goes on to the stop, and the summary lists
    // the bottoming with its load as a limit exceeded (a failed run's partial CSV and exit code 3
    // are checked on synthetic recordings in jindivik_acls_landing_summary_test.cpp).
    const auto r = run({"--sink-rate", "13", "--weight", "3600", "--approach-speed", "190", "--output", dir + "/crush"});
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_NE(r.out.find("LIMIT EXCEEDED      the trunk bottomed: the hard structure took up to "), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("outcome             landed, a limit exceeded (exit code 2)"), std::string::npos) << r.out;
    const std::string csv = slurp(dir + "/crush.csv");
    EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 1000) << "0.01 s rows to the stop";
    EXPECT_TRUE(fs::exists(dir + "/crush.png"));
  }
}

}  // namespace
