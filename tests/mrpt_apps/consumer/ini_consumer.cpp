// Creates maps from .ini text through MRPT's generic API alone, naming nothing of samplemap, as
// an MRPT program uses a map plugin; prints how many CSampleBasedMap it got.
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/maps/CMultiMetricMap.h>

#include <cstdio>
#include <string>

int main() {
    const mrpt::config::CConfigFileMemory config(
        "[MetricMap]\nCSampleBasedMap_count=1\n"
        "[MetricMap_CSampleBasedMap_00_learningOpts]\nreducer=gbs\nresolution=0.1\n");
    mrpt::maps::TSetOfMetricMapInitializers initializers;
    initializers.loadFromConfigFile(config, "MetricMap");
    mrpt::maps::CMultiMetricMap maps;
    maps.setListOfMaps(initializers);
    int sample_maps = 0;
    for (const auto& map : maps.maps)
        if (std::string(map->GetRuntimeClass()->className) ==
            "samplemap::mrpt_adapter::CSampleBasedMap")
            ++sample_maps;
    std::printf("%d\n", sample_maps);
    return 0;
}
