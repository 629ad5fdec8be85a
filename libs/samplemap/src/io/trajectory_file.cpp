#include "io/trajectory_file.h"

#include <algorithm>
#include <cmath>

#include "io/number_text.h"

namespace samplemap {

std::string tum_trajectory(const ScanLog& log) {
    const bool timed = std::all_of(log.scans.begin(), log.scans.end(),
                                   [](const Scan& scan) { return scan.time.has_value(); });
    std::string out = "# timestamp x y z qx qy qz qw\n";
    for (std::size_t k = 0; k < log.scans.size(); ++k) {
        const Scan& scan = log.scans[k];
        const Pose2& p = scan.robot_pose;
        const double time = timed ? *scan.time : static_cast<double>(k);
        for (const double v : {time, p.x, p.y, 0.0, 0.0, 0.0, std::sin(p.theta / 2)})
            out += round_trip_decimal(v) + ' ';
        out += round_trip_decimal(std::cos(p.theta / 2)) + '\n';
    }
    return out;
}

}  // namespace samplemap
