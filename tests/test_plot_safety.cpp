// Pictures are safe to draw from anyone's files, and checked before they are drawn.
//
// Nothing a data file or a flag says runs as a gnuplot command. gnuplot ends a command at a
// newline, so any text copied into a script is either refused where it enters (names read
// from data files must be the model's own; a picture's file name must be printable UTF-8)
// or made one line by gp_safe_text, the one function every script and data file goes
// through. Each attack vector of issue 21 is a case here, and every byte value is driven
// through every text field that reaches a script.

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_process.hpp"
#include "cli_runner.hpp"
#include "plot_text.hpp"

namespace gaitcycle::testing {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// What an attacker appends to a field: with a newline before it, gnuplot would run it.
std::string payload(const std::string& byte) { return byte + "system('touch PWNED')" + byte; }

// A JSON string literal of raw bytes, as a hostile file may hold them: control bytes
// escaped (JSON requires it), every other byte as it is, valid UTF-8 or not.
std::string json_literal(const std::string& raw) {
  std::string out = "\"";
  for (char c : raw) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\u%04x", u);
      out += hex;
    } else {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
  }
  return out + "\"";
}

// A two-point `continue` result of the simplest walker, as `continue --out` writes it.
Json branch_json() {
  const auto point = [](double gamma) {
    return Json{{"parameter", gamma},
                {"fixed_point", {0.2, 0.4, -0.2, -0.016}},
                {"period", 3.88},
                {"step_periods", {3.88}},
                {"eigenvalues", {{-0.19, 0.56}, {-0.19, -0.56}, {0.0, 0.0}, {0.0, 0.0}}},
                {"max_abs_eigenvalue", 0.59},
                {"stable", true}};
  };
  return Json{{"model", "simplest"},
              {"params", {{"gamma", 0.009}}},
              {"parameter", "gamma"},
              {"state_names", {"theta_st", "phi", "theta_st_dot", "phi_dot"}},
              {"branches",
               {{{"cycle_steps", 1},
                 {"status", "reached_end"},
                 {"message", ""},
                 {"seconds", 0.1},
                 {"bifurcations", Json::array()},
                 {"points", {point(0.009), point(0.010)}}}}}};
}

// A 2 x 2 basin CSV; `model_line` false leaves out `# model:` (the title is then the path).
std::string basin_csv(bool model_line) {
  return std::string(model_line ? "# model: simplest\n# params: gamma=0.009\n" : "") +
         "theta_st,theta_st_dot,outcome,steps,distance\n"
         "0.1,-0.3,converged,10,1.5\n0.2,-0.3,fell_forward,3,0.5\n"
         "0.1,-0.2,walking,40,6\n0.2,-0.2,fell_backward,2,0.1\n";
}

class PlotInjection : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temp_path("dir");
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  // Runs the CLI with these arguments (no shell: any byte but NUL passes as it is).
  CliRun run_args(const std::vector<std::string>& args) {
    const std::string out = dir_ + "/stdout", err = dir_ + "/stderr";
    CliProcess process(args, out, err);
    EXPECT_TRUE(process.started());
    CliRun r{process.wait(), slurp(out), slurp(err)};
    fs::remove(out);
    fs::remove(err);
    return r;
  }
  std::string write(const std::string& name, const std::string& content) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }
  // The picture ran no command, and either was drawn or was refused in one line.
  void expect_safe(const CliRun& r, const std::string& image, const std::string& what) {
    // gnuplot runs in the picture's folder, the CLI in the test's: PWNED would be in one.
    EXPECT_FALSE(fs::exists(dir_ + "/PWNED")) << what;
    EXPECT_FALSE(fs::exists("PWNED")) << what;
    if (r.exit_code == 0) {
      EXPECT_TRUE(fs::is_regular_file(image)) << what;
      EXPECT_EQ(r.err, "") << what;
    } else {
      EXPECT_EQ(r.exit_code, 2) << what << ": " << r.err;
      EXPECT_EQ(lines(r.err), 1) << what << ": " << r.err;
      EXPECT_TRUE(cli::is_printable_utf8(r.err.substr(0, r.err.size() - 1))) << what << ": " << r.err;
    }
  }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
};

// gp_safe_text keeps printable UTF-8 and replaces every other byte by U+FFFD, so that what
// gnuplot reads back from a quoted string is that text, one line, whatever the byte.
TEST_F(PlotInjection, EveryByteValueQuotesToOneLineThatGnuplotReadsBack) {
  const std::string replacement = "\xEF\xBF\xBD";
  std::string script;
  std::vector<std::string> expected;
  for (int b = 0; b < 256; ++b) {
    const std::string byte(1, char(b));
    const std::string text = "a" + payload(byte) + "b";
    const std::string quoted = cli::gp_quote(text);
    const bool kept = b >= 0x20 && b < 0x7f;
    EXPECT_EQ(quoted.find('\n'), std::string::npos) << b;
    EXPECT_EQ(quoted.find('\r'), std::string::npos) << b;
    EXPECT_EQ(quoted.find('\0'), std::string::npos) << b;
    EXPECT_EQ(cli::gp_safe_text(text), kept ? text : "a" + payload(replacement) + "b") << b;
    script += "print " + quoted + "\n";
    expected.push_back(cli::gp_safe_text(text));
  }
  // Valid multi-byte characters are kept; an overlong form, a surrogate, a code point past
  // U+10FFFF and a cut sequence are not.
  EXPECT_EQ(cli::gp_safe_text("γ θ_{st} √"), "γ θ_{st} √");
  for (const std::string bad : {"\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xE2\x88"}) {
    std::string each_replaced;
    for (std::size_t i = 0; i < bad.size(); ++i) each_replaced += replacement;
    EXPECT_EQ(cli::gp_safe_text("x" + bad), "x" + each_replaced);
  }
  write("bytes.gp", script);
  const CliRun printed = [&] {
    const std::string out = dir() + "/gnuplot.out";
    const int status = std::system(("cd " + dir() + " && gnuplot bytes.gp >" + out + " 2>&1").c_str());
    return CliRun{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), ""};
  }();
  ASSERT_EQ(printed.exit_code, 0) << printed.out;
  std::string want;
  for (const std::string& e : expected) want += e + "\n";
  EXPECT_EQ(printed.out, want);  // 256 lines, each the text itself: nothing ran
  EXPECT_FALSE(fs::exists(dir() + "/PWNED"));
}

// A long title is broken after its commas into lines that fit (issue 22: the kneed
// walker's title ran past both edges), and gnuplot reads it back as those lines.
TEST_F(PlotInjection, LongTitlesAreBrokenIntoLinesAfterCommas) {
  std::string title = "walker down the slope: kneed";
  for (int i = 0; i < 12; ++i) title += ", a" + std::to_string(i) + " = 0.375";
  const std::string expression = cli::gp_title(title, 60);
  write("title.gp", "print " + expression + "\n");
  const std::string out = dir() + "/title.out";
  ASSERT_EQ(std::system(("cd " + dir() + " && gnuplot title.gp >" + out + " 2>&1").c_str()), 0) << slurp(out);
  const std::string printed = slurp(out);
  std::string joined;
  std::size_t longest = 0;
  for (std::size_t a = 0; a < printed.size();) {
    const std::size_t b = printed.find('\n', a);
    longest = std::max(longest, b - a);
    joined += printed.substr(a, b - a);
    a = b + 1;
  }
  EXPECT_EQ(joined, title) << "the lines are the title, broken only where a comma was";
  EXPECT_GE(lines(printed), 3) << printed;
  EXPECT_LE(longest, 60u + 14u) << "at most a piece (', aN = 0.375') past the width";
  EXPECT_EQ(cli::gp_title("short, title", 60), "'short, title'");
}

// Issue 21's vectors: a newline in a `continue` JSON's model, parameter, state name or
// parameter key, given to plot branch or plot multipliers.
TEST_F(PlotInjection, ContinueJsonNamesMustBeTheModelsOwn) {
  struct Case {
    std::string field;
    std::function<void(Json&)> poison;
  };
  const std::vector<Case> cases = {
      {"model", [](Json& j) { j["model"] = "simplest" + payload("\n"); }},
      {"parameter", [](Json& j) { j["parameter"] = "gamma" + payload("\n"); }},
      {"state_names[1]", [](Json& j) { j["state_names"][1] = "phi" + payload("\n"); }},
      {"params.gamma" + payload("\\n"),
       [](Json& j) { j["params"] = Json{{"gamma" + payload("\n"), 0.009}}; }},
      {"branches[0].bifurcations[0].type",
       [](Json& j) {
         Json bif = j["branches"][0]["points"][0];
         bif["type"] = "fold" + payload("\n");
         j["branches"][0]["bifurcations"].push_back(bif);
       }},
  };
  for (const Case& c : cases)
    for (const std::string kind : {"branch", "multipliers"}) {
      Json j = branch_json();
      c.poison(j);
      const std::string input = write("evil.json", j.dump());
      const std::string image = dir() + "/p.png";
      const CliRun r = run_args({"plot", kind, input, "--out", image});
      expect_safe(r, image, c.field + " in plot " + kind);
      EXPECT_EQ(r.exit_code, 2) << c.field;
      EXPECT_NE(r.err.find(c.field + ": "), std::string::npos) << r.err;
      EXPECT_FALSE(fs::exists(image)) << c.field;
    }
  // The unpoisoned file draws: the refusals above are the poison's.
  const std::string input = write("good.json", branch_json().dump());
  const CliRun r = run_args({"plot", "branch", input, "--out", dir() + "/good.png"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(PlotInjection, NewlineInThePictureNameIsRefused) {
  const std::string input = write("good.json", branch_json().dump());
  const std::string image = dir() + "/a\nsystem('touch PWNED')\n.png";
  const CliRun r = run_args({"plot", "branch", input, "--out", image});
  expect_safe(r, image, "--out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("printable UTF-8"), std::string::npos) << r.err;
}

TEST_F(PlotInjection, BasinPathWithoutModelLineBecomesASafeTitle) {
  const std::string input = write("b\nsystem('touch PWNED')\n.csv", basin_csv(false));
  const std::string image = dir() + "/basin.png";
  const CliRun r = run_args({"plot", "basin", input, "--out", image});
  expect_safe(r, image, "plot basin's path");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string script = slurp(dir() + "/basin.gp");
  for (std::size_t at = script.find("system("); at != std::string::npos; at = script.find("system(", at + 1))
    EXPECT_NE(script[at - 1], '\n') << "a line of the script starts with system(";
}

// Every byte value in every text field that reaches a script: the JSON's names, the
// picture's file name and plot basin's input path (argv and paths cannot hold NUL, so byte
// 0 goes through the JSON fields only). Each run draws cleanly or is refused in one line,
// and none runs the payload.
TEST_F(PlotInjection, EveryByteInEveryFieldDrawsOrIsRefused) {
  // The cheapest picture to draw (a 2 x 2 basin, SVG) carries the argv fields.
  const std::string basin = write("basin.csv", basin_csv(true));
  int drawn = 0, refused = 0;
  for (int b = 0; b < 256; ++b) {
    const std::string byte(1, char(b));
    const std::string what = "byte " + std::to_string(b);
    // The JSON fields: never the model's own names, so always refused (or, for a byte that
    // is not UTF-8, not JSON at all).
    for (const auto& [field, name] : std::vector<std::pair<std::string, std::string>>{
             {"model", "\"simplest\""}, {"parameter", "\"parameter\":\"gamma\""},
             {"state", "\"theta_st\""}, {"key", "\"gamma\":"}}) {
      const std::string evil = json_literal("x" + payload(byte));
      const std::string replacement = field == "parameter" ? "\"parameter\":" + evil
                                      : field == "key"     ? evil + ":"
                                                           : evil;
      std::string text = branch_json().dump();
      text.replace(text.find(name), name.size(), replacement);
      const CliRun r = run_args({"plot", "branch", write("evil.json", text), "--out", dir() + "/j.svg"});
      expect_safe(r, dir() + "/j.svg", what + " in " + field);
      EXPECT_EQ(r.exit_code, 2) << what << " in " << field;
    }
    if (b == 0) continue;
    // The picture's file name (a slash makes a folder that does not exist: refused too).
    {
      const std::string image = dir() + "/pic" + payload(byte) + ".svg";
      const CliRun r = run_args({"plot", "basin", basin, "--out", image});
      expect_safe(r, image, what + " in --out");
      (r.exit_code == 0 ? drawn : refused)++;
      if (r.exit_code == 0) fs::remove(image);
    }
    // plot basin's input path, the title of a CSV without a model line.
    if (b != '/') {
      const std::string input = write("basin" + payload(byte) + ".csv", basin_csv(false));
      const std::string image = dir() + "/basin.svg";
      const CliRun r = run_args({"plot", "basin", input, "--out", image});
      expect_safe(r, image, what + " in plot basin's path");
      EXPECT_EQ(r.exit_code, 0) << what << ": " << r.err;
      fs::remove(input);
      fs::remove(image);
    }
  }
  // Printable ASCII but the slash draws under its own name; control bytes and lone
  // non-ASCII bytes (never UTF-8 alone) are refused.
  EXPECT_EQ(drawn, 0x7f - 0x20 - 1);
  EXPECT_EQ(refused, 255 - drawn);
}

TEST_F(PlotInjection, PlotBranchOfNoPointsIsAClearError) {
  Json j = branch_json();
  j["branches"][0]["points"] = Json::array();
  j["branches"][0]["status"] = "start_failed";
  const std::string input = write("empty.json", j.dump());
  const CliRun r = run_args({"plot", "branch", input, "--out", dir() + "/e.png"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("branches: no points to draw"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() + "/e.png"));
}

// One point (a continuation stopped at its start) has empty ranges, on which gnuplot warns:
// both pictures of it are drawn all the same.
TEST_F(PlotInjection, OnePointBranchIsDrawn) {
  Json j = branch_json();
  j["branches"][0]["points"].erase(1);
  const std::string input = write("one.json", j.dump());
  for (const std::string kind : {"branch", "multipliers"}) {
    const CliRun r = run_args({"plot", kind, input, "--out", dir() + "/" + kind + ".png"});
    EXPECT_EQ(r.exit_code, 0) << kind << ": " << r.err;
  }
}


// Every outcome basin writes is drawn, off_section's nan distance included.
TEST_F(PlotInjection, BasinOfEveryOutcomeIsDrawn) {
  const std::string input = write("all.csv", "# model: simplest\n# params: gamma = 0.0089999999999999993\n"
                                             "theta_st,theta_st_dot,outcome,steps,distance\n"
                                             "0.1,-0.3,converged,10,1.5\n0.2,-0.3,off_section,0,nan\n"
                                             "0.1,-0.2,integration_failed,1,0.5\n0.2,-0.2,no_heel_strike,1,0.1\n");
  const CliRun r = run_args({"plot", "basin", input, "--out", dir() + "/all.svg"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string script = slurp(dir() + "/all.gp");
  EXPECT_NE(script.find("'off section'"), std::string::npos);
  EXPECT_NE(script.find("'integration failed'"), std::string::npos);
  // The title's numbers in the shortest form that reads back the same (issue 22, item 6).
  EXPECT_NE(script.find("γ = 0.009'"), std::string::npos) << script;
}

// Issue 21, item 4: the places a picture goes are checked before drawing.
TEST_F(PlotInjection, OutThatIsADirectoryIsRefusedBeforeDrawing) {
  const std::string input = write("good.json", branch_json().dump());
  fs::create_directories(dir() + "/d.png");
  const CliRun r = run_args({"plot", "branch", input, "--out", dir() + "/d.png"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("d.png\": is a directory"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() + "/d.dat"));
  EXPECT_FALSE(fs::exists(dir() + "/d.gp"));
}

TEST_F(PlotInjection, OutThatLinksToADeviceIsRefusedAndTheLinkKept) {
  const std::string input = write("good.json", branch_json().dump());
  for (const std::string name : {"full.png", "full.dat", "full.gp"}) {
    const std::string link = dir() + "/" + name;
    fs::create_symlink("/dev/full", link);
    const CliRun r = run_args({"plot", "branch", input, "--out", dir() + "/full.png"});
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find(name + "\": exists and is not a regular file"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_symlink(link)) << name;
    fs::remove(link);
  }
}

// A gnuplot that draws `good` pictures with the real one, then fails: a --plot set that
// cannot be drawn whole leaves none of its pictures, and no folder it made.
std::string failing_gnuplot(const std::string& bin, int good) {
  fs::create_directories(bin);
  const std::string real = [] {
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "";
    for (std::size_t a = 0; a <= dirs.size();) {
      const std::size_t b = std::min(dirs.find(':', a), dirs.size());
      const std::string candidate = dirs.substr(a, b - a) + "/gnuplot";
      if (::access(candidate.c_str(), X_OK) == 0) return candidate;
      a = b + 1;
    }
    return std::string("/usr/bin/gnuplot");
  }();
  std::ofstream(bin + "/gnuplot") << "#!/bin/sh\nn=$(cat '" << bin << "/count' 2>/dev/null || echo 0)\n"
                                  << "echo $((n + 1)) > '" << bin << "/count'\n"
                                  << "[ \"$n\" -lt " << good << " ] && exec '" << real << "' \"$@\"\n"
                                  << "echo 'no space left on device' >&2\nexit 1\n";
  fs::permissions(bin + "/gnuplot", fs::perms::owner_all);
  return bin;
}

TEST_F(PlotInjection, APlotSetThatFailsLeavesNoPictureAndNoFolder) {
  const std::string bin = failing_gnuplot(dir() + "/bin", 2);
  const std::string pictures = dir() + "/pictures";
  const std::string cmd = "PATH='" + bin + ":/usr/bin:/bin' " + std::string(GAITCYCLE_CLI) + " find " +
                          problem("simplest.json") + " --plot " + pictures + " >/dev/null 2>" + dir() + "/err";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 3) << slurp(dir() + "/err");
  EXPECT_NE(slurp(dir() + "/err").find("no space left on device"), std::string::npos) << slurp(dir() + "/err");
  EXPECT_EQ(slurp(bin + "/count"), "3\n");  // two drawn, the third failed
  EXPECT_FALSE(fs::exists(pictures));

  // Into a folder that was there: its earlier pictures stay as they were.
  fs::create_directories(pictures);
  std::ofstream(pictures + "/angles.png") << "earlier";
  fs::remove(bin + "/count");
  std::system(cmd.c_str());
  EXPECT_EQ(slurp(pictures + "/angles.png"), "earlier");
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(pictures)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"angles.png"});
}

}  // namespace
}  // namespace gaitcycle::testing
