#include "experiment/report_sections.h"

#include <algorithm>
#include <cmath>

#include "experiment/charts.h"
#include "memory_figures.h"
#include "printf_text.h"

namespace rawlog_reducer {

void ReportWriter::write_memory_and_sigma_sections() {
    md += "## 6. Memory (Sec. 5.5, Fig. 5.15)\n\n";
    md +=
        "The counting grid of the thesis (hits and misses, 2 × 4 B per cell) over the samples' "
        "bounding box, MRPT's COccupancyGridMap2D and OctoMap's OcTree with every scan "
        "inserted, against a sample-based map (2 × 8 B per point), as `rawlog-reducer memory` "
        "measures them. \"Break-even k\": the map size at which the map needs as much as the "
        "counting grid.\n\n";
    md +=
        "| resolution, m | counting cells | counting grid MB | MRPT MB | OctoMap MB | gbs map MB | "
        "break-even k |\n|---:|---:|---:|---:|---:|---:|---:|\n";
    std::vector<MapMemory> maps;
    for (std::size_t i = 0; i < r.grids.size(); ++i) {
        const GridMemory& g = r.grids[i];
        md += format("| %g | %llu | %.3f | %.3f | %.3f | %.3f | %.0f |\n", g.resolution,
                     static_cast<unsigned long long>(g.counting.count()),
                     g.counting_bytes() / kMegabyte, static_cast<double>(g.mrpt.bytes) / kMegabyte,
                     static_cast<double>(g.octree.memory_bytes) / kMegabyte,
                     static_cast<double>(r.sizes[i] * samplemap::kDoublePointBytes) / kMegabyte,
                     g.counting_bytes() / static_cast<double>(samplemap::kDoublePointBytes));
        MapMemory m;
        m.path = format("gbs %g m", g.resolution);
        m.points = r.sizes[i];
        maps.push_back(m);
    }
    md += "\n";
    rep.pngs.emplace_back("fig-5.15-memory.png",
                          size_chart(r.grids, maps, r.n, samplemap::FigureFormat::Png));
    md += "![Fig. 5.15: memory against map size](fig-5.15-memory.png)\n\n";

    md += "## 7. Likelihood against σ (Fig. 2.3)\n\n";
    md += format(
        "Two models of k = %zu, gbs and fps (seed %llu), and their k-means results, evaluated "
        "at each σ.\n\n",
        r.sizes.front(), static_cast<unsigned long long>(s.options.seed));
    md +=
        "| σ, m | LL gbs | LL fps | \\|difference\\| / \\|LL gbs\\| | k-means gain from gbs | "
        "k-means gain from fps |\n|---:|---:|---:|---:|---:|---:|\n";
    for (std::size_t i = 0; i < r.sweep_sigmas.size(); ++i) {
        const SigmaPoint& v = r.sigma_ll[i];
        md += format("| %g | %.1f | %.1f | %.4f | %.1f | %.1f |\n", r.sweep_sigmas[i], v.gbs, v.fps,
                     std::abs(v.gbs - v.fps) / std::abs(v.gbs), v.kmeans_gbs - v.gbs,
                     v.kmeans_fps - v.fps);
    }
    md += "\n";
    {
        Chart c{"fig-2.3-sigma.png",
                "Fig. 2.3: LL of two models against sigma",
                "sigma, m",
                "LL, nats",
                {},
                true,
                false};
        samplemap::ChartSeries a{"gbs", {}, {}, {}}, b{"fps", {}, {}, {}};
        for (std::size_t i = 0; i < r.sweep_sigmas.size(); ++i) {
            a.points.emplace_back(r.sweep_sigmas[i], r.sigma_ll[i].gbs);
            b.points.emplace_back(r.sweep_sigmas[i], r.sigma_ll[i].fps);
        }
        c.series = {a, b};
        figure(c);
    }
}

}  // namespace rawlog_reducer
