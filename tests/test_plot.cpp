// `gaitcycle plot` end to end: every KIND draws a valid, non-trivial picture from a known
// gait, its data file holds the numbers it was drawn from, its script redraws it byte for
// byte, and bad input is one line, exit 2, with no file left behind.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli_runner.hpp"
#include "image_files.hpp"

namespace gaitcycle::testing {
namespace {

namespace fs = std::filesystem;

// Each test's folders: fresh and empty, unique to the test and process, removed at its end
// unless it failed (then its pictures are there to look at).
class Plot : public ::testing::Test {
 protected:
  std::string fresh_dir(const std::string& name) {
    const std::string dir = temp_path(name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    dirs_.push_back(dir);
    return dir;
  }
  void TearDown() override {
    if (!HasFailure())
      for (const std::string& dir : dirs_) fs::remove_all(dir);
  }

 private:
  std::vector<std::string> dirs_;
};

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A data file beside a picture: its data sets (gnuplot's `index`: two blank lines apart),
// each a list of rows of fields; `curve` counts the single blank lines within a set.
struct DataRow {
  int curve;
  std::vector<std::string> fields;
  double operator[](std::size_t i) const { return std::stod(fields.at(i)); }
};
using DataSets = std::vector<std::vector<DataRow>>;

DataSets read_data(const std::string& path) {
  DataSets sets;
  std::ifstream in(path);
  int blanks = 2, curve = 0;  // the file starts a data set
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) {
      ++blanks;
      continue;
    }
    if (line[0] == '#') continue;
    if (blanks >= 2) {
      sets.emplace_back();
      curve = 0;
    } else if (blanks == 1) {
      ++curve;
    }
    blanks = 0;
    std::istringstream fields(line);
    DataRow row{curve, {}};
    for (std::string f; fields >> f;) row.fields.push_back(f.front() == '"' ? f.substr(1, f.size() - 2) : f);
    sets.back().push_back(row);
  }
  return sets;
}

// The CLI run with PATH set to `path` (to hide gnuplot, or to put a fake one first).
CliRun run_with_path(const std::string& path, const std::string& args) {
  const std::string out = temp_path("stdout"), err = temp_path("stderr");
  const std::string cmd = "PATH='" + path + "' " + std::string(GAITCYCLE_CLI) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  CliRun r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

nlohmann::json json_of(const CliRun& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

// `gnuplot NAME.gp` run in the picture's folder writes the same bytes again.
void expect_redrawn_identically(const std::string& dir, const std::string& image) {
  const std::string stem = image.substr(0, image.rfind('.'));
  const std::vector<unsigned char> before = file_bytes(dir + "/" + image);
  fs::remove(dir + "/" + image);
  const std::string cmd = "cd '" + dir + "' && gnuplot " + stem + ".gp >gnuplot.out 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(dir + "/gnuplot.out");
  EXPECT_EQ(file_bytes(dir + "/" + image), before) << image << " redrawn differently";
  fs::remove(dir + "/gnuplot.out");
}

// Okabe-Ito blue and vermillion: the first two curves of every picture.
constexpr std::uint32_t kBlue = 0x0072B2, kVermillion = 0xD55E00;

// A PNG at least 800 pixels wide in which the first two curve colours cover at least
// `min_pixels` pixels each (a line 3 px wide and a few hundred long; axes and text are black
// and grey, so an empty plot has none).
void expect_png_with_curves(const std::string& path, int min_pixels) {
  const PngImage png = read_png(path);
  ASSERT_TRUE(png.valid) << path << ": " << png.error;
  EXPECT_GE(png.width, 800) << path;
  EXPECT_GE(png.count(kBlue), min_pixels) << path;
  EXPECT_GE(png.count(kVermillion), min_pixels) << path;
}

TEST_F(Plot, AnglesStartAtTheFixedPointFindReports) {
  const auto found = json_of(run("find " + problem("simplest.json") + " --json"));
  const std::string dir = fresh_dir("angles");
  const CliRun r = run("plot angles " + problem("simplest.json") + " --out " + dir + "/angles.png");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"angles.dat", "angles.gp", "angles.png"}));
  expect_png_with_curves(dir + "/angles.png", 1000);

  const DataSets data = read_data(dir + "/angles.dat");
  ASSERT_EQ(data.size(), 2u) << "the walk and its events";
  // The same solve as find's, written in round-trip digits: equal but for the text (the
  // issue's 1e-12).
  const DataRow& first = data[0].front();
  EXPECT_EQ(first[0], 0.0) << "time 0";
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(first[3 + i], found["fixed_point"][i].get<double>(), 1e-12) << i;
  // Three steps by default, one heel strike each, a period apart: the event simulation
  // reproduces the solver's period to its verification tolerance (1e-8).
  ASSERT_EQ(data[1].size(), 3u);
  const double T = found["period"].get<double>();
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(data[1][k][0], (k + 1) * T, 1e-8) << k;
  EXPECT_EQ(data[0].back()[1], 2.0) << "the last sample is in the third step";
  expect_redrawn_identically(dir, "angles.png");
}

TEST_F(Plot, PhasesOfTheirOwnSizeAreDrawnByName) {
  // The kneed walker's free-knee phase has 6 coordinates, its section 4: every sample and
  // event is written in the section's columns by name (theta_st_dot is the section's
  // third coordinate but the unlocked phase's fourth, after theta_shank).
  const auto found = json_of(run("find " + problem("kneed_hsu_chen.json") + " --json"));
  const std::string dir = fresh_dir("kneed_angles");
  const CliRun r = run("plot angles " + problem("kneed_hsu_chen.json") + " --out " + dir + "/angles.png");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const DataSets data = read_data(dir + "/angles.dat");
  ASSERT_EQ(data.size(), 2u);
  const DataRow& first = data[0].front();
  ASSERT_EQ(first.fields.size(), 7u) << "time step phase + the section's 4 coordinates";
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(first[3 + i], found["fixed_point"][i].get<double>(), 1e-12) << i;
  // Two events per step (knee strike, heel strike); the heel strike lands on the section:
  // theta_thigh+ = -theta_st+.
  ASSERT_EQ(data[1].size(), 6u);
  const DataRow& heel = data[1][1];
  EXPECT_EQ(heel[2], 1.0) << "phase locked";
  EXPECT_NEAR(heel[3 + 4 + 1], -heel[3 + 4 + 0], 1e-9);
  // Its walk animates (knees drawn): over 2 to 4 steps the final heel strike fell within a
  // frame of the previous pose, an empty GIF frame difference that gnuplot refused.
  for (int steps : {2, 3, 4}) {
    const CliRun w = run("plot walk " + problem("kneed_hsu_chen.json") + " --steps " + std::to_string(steps) +
                         " --out " + dir + "/walk" + std::to_string(steps) + ".gif");
    EXPECT_EQ(w.exit_code, 0) << steps << " steps: " << w.err;
  }
}

TEST_F(Plot, PhasePlaneCycleClosesThroughTheImpact) {
  // Curved feet (r = 0.05), as an SVG, over one step: the heel strike's jump lands on the
  // fixed point again.
  const std::string dir = fresh_dir("phase");
  const CliRun r = run("plot phase " + problem("table1_curved_long.json") + " --out " + dir + "/cycle.svg");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = slurp(dir + "/cycle.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"1000\""), std::string::npos);
  EXPECT_NE(svg.find("rgb(  0, 114, 178)"), std::string::npos) << "the first curve's colour";
  EXPECT_NE(svg.find("rgb(213,  94,   0)"), std::string::npos) << "the second curve's colour";
  const DataSets data = read_data(dir + "/cycle.dat");
  ASSERT_EQ(data.size(), 2u);
  ASSERT_EQ(data[1].size(), 1u) << "one heel strike";
  // A fixed point to the event check's tolerance (1e-8): x+ of the impact is x*.
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(data[1][0][3 + 4 + i], data[0].front()[3 + i], 1e-8) << i;
  EXPECT_GT(data[0].size(), 300u) << "sampled every period/400";
  expect_redrawn_identically(dir, "cycle.svg");
}

TEST_F(Plot, MultipliersOfAGaitAreThoseFindReports) {
  // The unstable short gait (a multiplier near 4), as a PDF.
  const std::string args = problem("simplest.json") + " --state 0.1939,0.3879,-0.2039,-0.0151 --solver newton";
  const auto found = json_of(run("find " + args + " --json"));
  const std::string dir = fresh_dir("multipliers");
  ASSERT_EQ(run("plot multipliers " + args + " --out " + dir + "/mu.pdf").exit_code, 0);
  EXPECT_TRUE(starts_with(dir + "/mu.pdf", "%PDF"));
  EXPECT_GT(fs::file_size(dir + "/mu.pdf"), 10000u) << "a page with axes, circle, points and labels";
  const DataSets data = read_data(dir + "/mu.dat");
  ASSERT_EQ(data.size(), 1u);
  const auto& mu = found["section_eigenvalues"];
  ASSERT_EQ(data[0].size(), mu.size());
  // The same multipliers (the same computation, written in round-trip digits).
  for (std::size_t i = 0; i < mu.size(); ++i) {
    EXPECT_NEAR(data[0][i][0], mu[i][0].get<double>(), 1e-12);
    EXPECT_NEAR(data[0][i][1], mu[i][1].get<double>(), 1e-12);
  }
  EXPECT_NEAR(data[0][0][2], 4.0039, 1e-4) << "README: the short gait's multiplier";
}

TEST_F(Plot, BranchDataIsTheContinueJson) {
  // The simplest walker through its period doubling onto the period-2 branch.
  const std::string dir = fresh_dir("branch");
  const std::string json = dir + "/cascade.json";
  ASSERT_EQ(run("continue " + problem("simplest_cascade.json") + " --to 0.0172 --cascade 2 --out " + json).exit_code, 0);
  const auto branches = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(branches["branches"].size(), 2u);
  ASSERT_EQ(run("plot branch " + json + " --out " + dir + "/branch.png").exit_code, 0);
  expect_png_with_curves(dir + "/branch.png", 1000);

  const DataSets data = read_data(dir + "/branch.dat");
  ASSERT_EQ(data.size(), 3u) << "points, step periods, bifurcations";
  // Set 0: every point in order, its numbers exactly the JSON's (shortest round-trip text
  // both ways), and each bifurcation between the two points it lies between, stable like
  // the stable one: the solid (stable) curve reaches the doubling, the dashed goes on.
  std::size_t row = 0, bifurcation_rows = 0;
  const auto expect_row = [&](const DataRow& d, std::size_t b, const nlohmann::json& p, double stable) {
    EXPECT_EQ(d[0], double(b));
    EXPECT_EQ(d[1], branches["branches"][b]["cycle_steps"].get<double>());
    EXPECT_EQ(d[2], p["parameter"].get<double>());
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(d[3 + i], p["fixed_point"][i].get<double>());
    EXPECT_EQ(d[7], p["period"].get<double>());
    EXPECT_EQ(d[8], p["max_abs_eigenvalue"].get<double>());
    EXPECT_EQ(d[9], stable);
  };
  for (std::size_t b = 0; b < 2; ++b) {
    const auto& points = branches["branches"][b]["points"];
    const auto& bifs = branches["branches"][b]["bifurcations"];
    for (std::size_t i = 0; i < points.size(); ++i) {
      ASSERT_LT(row, data[0].size());
      expect_row(data[0][row++], b, points[i], points[i]["stable"].get<bool>() ? 1.0 : 0.0);
      for (const auto& bif : bifs) {
        if (i + 1 == points.size()) break;
        const double lo = std::min(points[i]["parameter"].get<double>(), points[i + 1]["parameter"].get<double>());
        const double hi = std::max(points[i]["parameter"].get<double>(), points[i + 1]["parameter"].get<double>());
        const double at = bif["parameter"].get<double>();
        if (at < lo || at > hi) continue;
        ASSERT_LT(row, data[0].size());
        const bool stable_side = points[i]["stable"].get<bool>() || points[i + 1]["stable"].get<bool>();
        EXPECT_NE(points[i]["stable"], points[i + 1]["stable"]) << "a doubling changes the stability";
        expect_row(data[0][row++], b, bif, stable_side ? 1.0 : 0.0);
        ++bifurcation_rows;
      }
    }
  }
  EXPECT_EQ(row, data[0].size());
  EXPECT_EQ(bifurcation_rows, 1u) << "the period doubling, on the period-1 branch";
  // Set 1: one curve for the period-1 branch's step, two for the period-2 branch's.
  std::set<std::pair<double, double>> curves;
  for (const DataRow& d : data[1]) curves.insert({d[0], d[3]});
  EXPECT_EQ(curves.size(), 3u);
  // Set 2: the period doubling, labelled.
  ASSERT_EQ(data[2].size(), 1u);
  const auto& pd = branches["branches"][0]["bifurcations"][0];
  EXPECT_EQ(data[2][0][2], pd["parameter"].get<double>());
  EXPECT_EQ(data[2][0].fields.at(10), "period_doubling");
  EXPECT_EQ(data[2][0].fields.at(11), "PD");
  expect_redrawn_identically(dir, "branch.png");

  // The multipliers along both branches: every point's, coloured by the parameter.
  ASSERT_EQ(run("plot multipliers " + json + " --out " + dir + "/loci.png").exit_code, 0);
  const PngImage loci_png = read_png(dir + "/loci.png");
  ASSERT_TRUE(loci_png.valid) << loci_png.error;
  EXPECT_GE(loci_png.width, 800);
  EXPECT_GT(std::set<std::uint32_t>(loci_png.pixels.begin(), loci_png.pixels.end()).size(), 100u)
      << "points and colour box shaded by the parameter";
  const DataSets loci = read_data(dir + "/loci.dat");
  std::size_t multipliers = 0;
  for (const auto& b : branches["branches"])
    for (const auto& p : b["points"]) multipliers += p["eigenvalues"].size();
  EXPECT_EQ(loci[0].size(), multipliers);
  ASSERT_EQ(loci[1].size(), 1u);
  EXPECT_NEAR(loci[1][0][3], -1.0, 1e-6) << "the doubling's multiplier (located to 1e-9 in arclength)";
}

// The leg outlines (polylines from the hip) of data set `pose` of a walk picture.
std::vector<std::vector<Eigen::Vector2d>> outlines(const DataSets& data, std::size_t pose) {
  std::vector<std::vector<Eigen::Vector2d>> lines;
  int curve = -1;
  for (const DataRow& d : data.at(pose)) {
    if (d.curve != curve) lines.emplace_back(), curve = d.curve;
    lines.back().push_back({d[0], d[1]});
  }
  return lines;
}

TEST_F(Plot, WalkFollowsTheSlopeWithFeetDrawnToShape) {
  const std::string dir = fresh_dir("walk");
  // The flat-feet walker (c = d = 1e-4) animated over two steps.
  ASSERT_EQ(run("plot walk " + problem("table1_flat_long.json") + " --steps 2 --out " + dir + "/walk.gif").exit_code, 0);
  const GifInfo gif = read_gif(dir + "/walk.gif");
  ASSERT_TRUE(gif.valid);
  EXPECT_GE(gif.width, 800);
  // Real time for 1 m legs: a frame per 0.04 s / 0.319 s = 0.125 time units, two steps of 3.83.
  EXPECT_GE(gif.frames, 55);
  const DataSets walk = read_data(dir + "/walk.dat");
  EXPECT_EQ(int(walk.size()), gif.frames + 1) << "the slope, then a data set per frame";
  // The slope goes down at gamma = 0.001 (the angle read back from gravity: round-off only).
  const double gamma = 0.001;
  EXPECT_NEAR((walk[0][1][1] - walk[0][0][1]) / (walk[0][1][0] - walk[0][0][0]), -std::tan(gamma), 1e-12);
  // Soles: each leg is hip, ankle, heel, toe, with heel to toe c + d = 2e-4 across the leg.
  for (const auto& leg : outlines(walk, 1)) {
    ASSERT_EQ(leg.size(), 4u);
    EXPECT_NEAR((leg[3] - leg[2]).norm(), 2e-4, 1e-12);
    EXPECT_NEAR((leg[3] - leg[2]).dot(leg[1] - leg[0]), 0.0, 1e-12);
  }
  // The walker goes down the slope without jumps: the hip moves at most ~0.25 l per time
  // unit, so 0.05 between frames; a missed frame shift would jump by a step (~0.19).
  for (std::size_t f = 2; f < walk.size(); ++f)
    EXPECT_LT((outlines(walk, f)[0][0] - outlines(walk, f - 1)[0][0]).norm(), 0.05) << "frame " << f;
  const double travelled = outlines(walk, walk.size() - 1)[0][0].x() - outlines(walk, 1)[0][0].x();
  // Two steps of 2 sin(theta*) (theta* = 0.09702464, README), lengthened by the soles (2e-4).
  EXPECT_NEAR(travelled, 2 * 2 * std::sin(0.09702464), 1e-3);
  expect_redrawn_identically(dir, "walk.gif");

  // Round feet (r = 0.05) as a strip of poses: the arc's points lie on its circle.
  ASSERT_EQ(run("plot walk " + problem("table1_curved_long.json") + " --out " + dir + "/strip.png").exit_code, 0);
  const PngImage strip = read_png(dir + "/strip.png");
  ASSERT_TRUE(strip.valid) << strip.error;
  EXPECT_GE(strip.width, 800);
  std::set<std::uint32_t> colours(strip.pixels.begin(), strip.pixels.end());
  EXPECT_GT(colours.size(), 100u) << "poses shaded by time";
  const DataSets poses = read_data(dir + "/strip.dat");
  EXPECT_GE(poses.size(), 1u + 4 * 3) << "four steps, three poses each";
  for (const auto& leg : outlines(poses, 1)) {
    ASSERT_EQ(leg.size(), 2u + 13u) << "hip, arc centre, the arc";
    for (std::size_t i = 2; i < leg.size(); ++i) EXPECT_NEAR((leg[i] - leg[1]).norm(), 0.05, 1e-12);
  }
  // Point feet: a leg is a segment of length 1.
  ASSERT_EQ(run("plot walk " + problem("simplest.json") + " --steps 1 --out " + dir + "/point.svg").exit_code, 0);
  for (const auto& leg : outlines(read_data(dir + "/point.dat"), 1)) {
    ASSERT_EQ(leg.size(), 2u);
    EXPECT_NEAR((leg[1] - leg[0]).norm(), 1.0, 1e-12);
  }
}

TEST_F(Plot, BasinMapFromItsCsv) {
  // A 5 x 4 grid, theta_st fastest, as issue 11's basin writes it.
  const std::string dir = fresh_dir("basin");
  const std::string csv = dir + "/basin.csv";
  const char* outcomes[4][5] = {{"fell_forward", "fell_forward", "walking", "fell_forward", "fell_forward"},
                                {"fell_backward", "converged", "converged", "converged", "no_heel_strike"},
                                {"fell_backward", "converged", "converged", "walking", "no_heel_strike"},
                                {"fell_backward", "fell_backward", "walking", "no_heel_strike", "no_heel_strike"}};
  {
    std::ofstream out(csv);
    out << "# basin: simplest walker\n# model: simplest\n# params: gamma=0.009\n# fixed_point: 0.2, -0.2\n"
        << "theta_st,theta_st_dot,outcome,steps,distance\n";
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i)
        out << 0.1 + 0.05 * i << "," << -0.3 + 0.05 * j << "," << outcomes[j][i] << "," << 10 + i << ",1.5\n";
  }
  ASSERT_EQ(run("plot basin " + csv + " --out " + dir + "/basin.png").exit_code, 0);
  const PngImage png = read_png(dir + "/basin.png");
  ASSERT_TRUE(png.valid) << png.error;
  EXPECT_GE(png.width, 800);
  // Every outcome's colour covers its cells (each ~130 x 170 px here), more than its legend box.
  for (std::uint32_t colour : {0x009E73u, 0x56B4E9u, 0xD55E00u, 0xE69F00u, 0xCC79A7u})
    EXPECT_GT(png.count(colour), 10000) << std::hex << colour;
  const DataSets data = read_data(dir + "/basin.dat");
  ASSERT_EQ(data.size(), 2u);
  ASSERT_EQ(data[0].size(), 20u);
  const std::vector<std::string> codes = {"converged", "walking", "fell_forward", "fell_backward", "no_heel_strike"};
  for (int c = 0; c < 20; ++c) {
    const std::string& o = outcomes[c / 5][c % 5];
    EXPECT_EQ(data[0][c][2], double(std::find(codes.begin(), codes.end(), o) - codes.begin())) << c;
    EXPECT_EQ(data[0][c].curve, c / 5) << "a curve per grid row";
  }
  EXPECT_EQ(data[1][0][0], 0.2);
  EXPECT_EQ(data[1][0][1], -0.2);
  expect_redrawn_identically(dir, "basin.png");

  // --fixed-point overrides the comment; an interrupted grid leaves its missing cells empty.
  {
    std::ofstream out(csv, std::ios::app);
    out << "0.1,-0.1,converged,3,1\n# interrupted\n";
  }
  ASSERT_EQ(run("plot basin " + csv + " --fixed-point 0.21,-0.19 --out " + dir + "/cut.png").exit_code, 0);
  const DataSets cut = read_data(dir + "/cut.dat");
  ASSERT_EQ(cut[0].size(), 25u);
  EXPECT_EQ(cut[0][20][2], 0.0);
  for (int c = 21; c < 25; ++c) EXPECT_TRUE(std::isnan(cut[0][c][2])) << c;
  EXPECT_EQ(cut[1][0][0], 0.21);
}

TEST_F(Plot, FindAndContinueWriteTheirPicturesInOneGo) {
  const std::string dir = fresh_dir("sets");
  const auto found = json_of(run("find " + problem("simplest.json") + " --json --plot " + dir + "/gait"));
  EXPECT_EQ(found["model"], "simplest") << "stdout is still the JSON object";
  EXPECT_EQ(files_in(dir + "/gait"),
            (std::vector<std::string>{"angles.dat", "angles.gp", "angles.png", "multipliers.dat", "multipliers.gp",
                                      "multipliers.png", "phase.dat", "phase.gp", "phase.png", "walk.dat",
                                      "walk.gif", "walk.gp"}));
  EXPECT_NEAR(read_data(dir + "/gait/angles.dat")[0].front()[3], found["fixed_point"][0].get<double>(), 1e-12);
  EXPECT_GT(read_gif(dir + "/gait/walk.gif").frames, 100) << "four steps";

  const std::string json = dir + "/branch.json";
  ASSERT_EQ(run("continue " + problem("table2_point_slope.json") + " --to 0.0095 --out " + json + " --plot " +
                dir + "/branch").exit_code,
            0);
  EXPECT_EQ(files_in(dir + "/branch"), (std::vector<std::string>{"branch.dat", "branch.gp", "branch.png",
                                                                  "multipliers.dat", "multipliers.gp",
                                                                  "multipliers.png"}));
  const DataSets data = read_data(dir + "/branch/branch.dat");
  const auto branches = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(data[0].size(), branches["branches"][0]["points"].size());
  EXPECT_EQ(data[0].back()[2], branches["branches"][0]["points"].back()["parameter"].get<double>());
}

// One line on stderr naming what is wrong, exit 2, nothing on stdout, no file written.
void expect_refused(const std::string& args, const std::string& part, const std::string& dir) {
  const CliRun r = run(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_EQ(lines(r.err), 1) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << args << "\n" << r.err;
  EXPECT_EQ(r.out, "") << args;
  EXPECT_TRUE(files_in(dir).empty()) << args;
}

TEST_F(Plot, BadInputIsOneLineAndLeavesNoFile) {
  const std::string dir = fresh_dir("bad");
  const std::string out = " --out " + dir + "/x.png";
  const std::string simplest = problem("simplest.json");
  expect_refused("plot gait " + simplest + out, "plot KIND = \"gait\": must be one of angles, phase", dir);
  expect_refused("plot angles " + simplest + " --out " + dir + "/x.jpg", "--out = \"" + dir + "/x.jpg\": extension \".jpg\"", dir);
  expect_refused("plot angles " + simplest + " --out " + dir + "/x.gif", ".gif is for plot walk", dir);
  expect_refused("plot angles " + simplest + " --out " + dir + "/none/x.png", "its folder \"" + dir + "/none\" does not exist", dir);
  expect_refused("plot branch " + simplest + out, "is a problem file; branch draws a `continue` result", dir);
  expect_refused("plot walk " + simplest + " --steps 0" + out, "--steps = 0: must be an integer in [1, 200]", dir);
  expect_refused("plot angles " + simplest + " --fixed-point 1,2" + out, "--fixed-point", dir);
  expect_refused("plot angles " + simplest + " --set gamma=2" + out, "gamma", dir);
  expect_refused("plot angles " + problem("missing.json") + out, "missing.json", dir);
  const std::string inputs = fresh_dir("bad_inputs");
  const std::string branch = inputs + "/branch.json";
  std::ofstream(branch) << R"({"model": "simplest", "parameter": "gamma", "params": {"gamma": 0.009},
                               "state_names": ["theta_st", "phi", "theta_st_dot", "phi_dot"],
                               "branches": [{"cycle_steps": 1, "status": "reached_end",
                                             "bifurcations": [], "points": [{"parameter": 0.009}]}]})";
  expect_refused("plot angles " + branch + out, "is a `continue` result", dir);
  expect_refused("plot branch " + branch + out, ": branches[0].points[0].fixed_point: missing", dir);
  expect_refused("plot branch " + branch + " --set gamma=0.01" + out, "--set: not for plot branch", dir);
  const std::string csv = inputs + "/basin.csv";
  std::ofstream(csv) << "theta_st,theta_st_dot,outcome,steps,distance\n0.1,-0.2,flew,1,1\n";
  expect_refused("plot basin " + csv + out, "outcome = \"flew\": must be one of converged, walking", dir);
  expect_refused("find " + simplest + " --all --plot " + dir + "/sets", "--plot draws one gait", dir);
  // Without gnuplot on PATH: said before any work.
  const CliRun none = run_with_path("/nonexistent", "plot angles " + simplest + out);
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_EQ(lines(none.err), 1) << none.err;
  EXPECT_NE(none.err.find("gnuplot: not found on PATH"), std::string::npos) << none.err;
  EXPECT_NE(none.err.find("gnuplot-nox"), std::string::npos) << none.err;
  EXPECT_TRUE(files_in(dir).empty());
}

TEST_F(Plot, GnuplotFailureBecomesTheErrorAndLeavesNoFile) {
  // A gnuplot that rejects the script: its words are the error, and the data and script
  // written for it are removed with the half-made image.
  const std::string dir = fresh_dir("broken");
  const std::string bin = fresh_dir("broken_bin");
  // Its arguments: -e "datafile = '...'; outfile = '...'", then the script; it makes a
  // half image at outfile.
  std::ofstream(bin + "/gnuplot") << "#!/bin/sh\necho 'line 7: undefined variable: boom' >&2\n"
                                     "out=$(printf '%s' \"$2\" | sed \"s/.*outfile = '\\([^']*\\)'.*/\\1/\")\n"
                                     "echo half > \"$out\"\nexit 1\n";
  fs::permissions(bin + "/gnuplot", fs::perms::owner_all);
  const CliRun r = run_with_path(bin, "plot angles " + problem("simplest.json") + " --out " + dir + "/a.png");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("gnuplot failed to draw " + dir + "/a.png (exit 1): line 7: undefined variable: boom"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(files_in(dir).empty());
}

}  // namespace
}  // namespace gaitcycle::testing
