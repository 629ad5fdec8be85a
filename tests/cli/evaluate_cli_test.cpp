// rawlog-reducer evaluate end to end: its figures against the library's exact evaluation and
// a brute-force sum written here, and every way of calling it wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "samplemap/evaluation/likelihood.h"
#include "test_data.h"

namespace {

using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;
using samplemap::test::write_file;
using Points = std::vector<Eigen::Vector2d>;

constexpr double kPi = 3.14159265358979323846;

/// Eq. 2.7 with the 2-D normaliser, term by term: Σ_i ln[(1/k) Σ_j N(x_i; μ_j, σ²I)], each
/// inner sum as log-sum-exp around its largest exponent.
double brute_force_log_likelihood(const Points& data, const Points& model, double sigma) {
    const double k = static_cast<double>(model.size());
    double ll = 0;
    for (const Eigen::Vector2d& x : data) {
        double top = -std::numeric_limits<double>::infinity();
        for (const Eigen::Vector2d& mu : model)
            top = std::max(top, -(x - mu).squaredNorm() / (2 * sigma * sigma));
        double sum = 0;
        for (const Eigen::Vector2d& mu : model)
            sum += std::exp(-(x - mu).squaredNorm() / (2 * sigma * sigma) - top);
        ll += top + std::log(sum) - std::log(k) - std::log(2 * kPi * sigma * sigma);
    }
    return ll;
}

std::string xy_lines(const Points& points) {
    std::string text = "# x y, written by the test\n";
    char line[80];
    for (const Eigen::Vector2d& p : points) {
        std::snprintf(line, sizeof line, "%.17g %.17g\n", p.x(), p.y());
        text += line;
    }
    return text;
}

class EvaluateCli : public ::testing::Test {
  protected:
    void SetUp() override {
        intel_ = samplemap::test::carmen_log("intel");
        SAMPLEMAP_REQUIRE_FILE(intel_);
    }
    std::string intel_;
};

TEST_F(EvaluateCli, TextMapMatchesTheExactAndTheBruteForceLikelihood) {
    const Points& data = samplemap::test::carmen_samples("intel");
    Points model = samplemap::test::every_nth(data, 500, 7);  // 312 real samples
    model.push_back({100.0, 100.0});                          // and one that is none
    const auto map = write_file("map.txt", xy_lines(model));
    const auto run = rawlog_reducer("evaluate '" + intel_ + "' '" + map.string() +
                                    "' --sigma 0.05,0.2 --alpha 50,100 --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(run.err.empty()) << run.err;
    const nlohmann::json report = nlohmann::json::parse(run.out);
    EXPECT_EQ(report["points"], model.size());
    EXPECT_EQ(report["samples"], data.size());
    ASSERT_EQ(report["log_likelihood"].size(), 2u);
    for (const nlohmann::json& ll : report["log_likelihood"]) {
        const double sigma = ll["sigma_m"];
        const double exact = samplemap::log_likelihood_exact(data, model, sigma);
        const double brute = brute_force_log_likelihood(data, model, sigma);
        EXPECT_NEAR(ll["log_likelihood"].get<double>(), exact, 1e-9 * std::abs(exact)) << sigma;
        EXPECT_NEAR(ll["log_likelihood"].get<double>(), brute, 1e-9 * std::abs(brute)) << sigma;
    }
    double error = 0;
    for (const Eigen::Vector2d& x : data) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector2d& mu : model)
            nearest = std::min(nearest, (x - mu).squaredNorm());
        error += nearest;
    }
    const double reported_error = report["squared_error_m2"];
    EXPECT_NEAR(reported_error, error, 1e-9 * error);
    const double k = static_cast<double>(model.size()), n = static_cast<double>(data.size());
    EXPECT_NEAR(report["bic_e"][1]["bic_e"].get<double>(), 100 * reported_error + k * std::log(n),
                1e-9 * error * 100);
    EXPECT_EQ(report["real_samples"], model.size() - 1);
}

TEST_F(EvaluateCli, WarnsAboutAMapOfOtherData) {
    const std::string aces = samplemap::test::carmen_log("aces");
    SAMPLEMAP_REQUIRE_FILE(aces);
    const std::string map = (scratch_dir() / "aces.samplemap").string();
    ASSERT_EQ(
        rawlog_reducer("reduce '" + aces + "' --resolution 0.5 -o '" + map + "' --quiet").exit_code,
        0);
    const auto run = rawlog_reducer("evaluate '" + intel_ + "' '" + map + "'");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.err.find("warning: " + map + " was learned from aces-corrected.log.gz"),
              std::string::npos)
        << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_NE(run.out.find("real samples    0 of"), std::string::npos) << run.out;
}

TEST_F(EvaluateCli, RefusesBadCallsWithOneLine) {
    const std::string in = "'" + intel_ + "' ";
    const auto good = write_file("good.txt", "1 2\n").string();
    const auto garbage = write_file("garbage.txt", "1 2\n3 4\nthree four\n").string();
    const auto truncated = write_file("cut.ply",
                                      "ply\nformat ascii 1.0\nelement vertex 9\nproperty float x\n"
                                      "property float y\nend_header\n1 2\n")
                               .string();
    struct Case {
        std::string arguments;
        int exit_code;
        std::string message;
    };
    const Case cases[] = {
        {in + "'" + good + "' --sigma 0", 2, "--sigma"},
        {in + "'" + good + "' --sigma -1", 2, "--sigma"},
        {in + "'" + good + "' --sigma 0.05,x", 2, "--sigma"},
        {in + "'" + good + "' --alpha 0", 2, "--alpha"},
        {in + "'" + (scratch_dir() / "none.txt").string() + "'", 1, "none.txt: no such file"},
        {in + "'" + garbage + "'", 1, "garbage.txt:3: not a finite number"},
        {in + "'" + truncated + "'", 1, "cut.ply:8: file ends"},
        {in + "'" + scratch_dir().string() + "'", 1, ""},
        {in, 2, "MAP"},
    };
    for (const Case& c : cases) {
        const auto run = rawlog_reducer("evaluate " + c.arguments);
        EXPECT_EQ(run.exit_code, c.exit_code) << c.arguments << "\n" << run.err;
        EXPECT_NE(run.err.find(c.message), std::string::npos) << run.err;
        EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
        EXPECT_TRUE(run.out.empty()) << run.out;
    }
}

}  // namespace
