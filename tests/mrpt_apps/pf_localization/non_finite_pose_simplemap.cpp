// Writes a copy of an MRPT simplemap whose first keyframe has a NaN pose: a map_file that a
// particle filter's configuration may point to by mistake.
//   non_finite_pose_simplemap IN.simplemap[.gz] OUT.simplemap
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>

#include <cstdio>
#include <limits>
#include <memory>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s IN.simplemap OUT.simplemap\n", argv[0]);
        return 2;
    }
    mrpt::maps::CSimpleMap map;
    if (!map.loadFromFile(argv[1]) || map.empty()) {
        std::fprintf(stderr, "%s: cannot read a simplemap with keyframes\n", argv[1]);
        return 1;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto pose =
        std::make_shared<mrpt::poses::CPose3DPDFGaussian>(mrpt::poses::CPose3D(nan, 0, 0, 0, 0, 0));
    map.set(0, pose, mrpt::obs::CSensoryFrame::Ptr());  // an empty frame pointer keeps the frame
    if (!map.saveToFile(argv[2])) {
        std::fprintf(stderr, "%s: cannot write\n", argv[2]);
        return 1;
    }
    return 0;
}
