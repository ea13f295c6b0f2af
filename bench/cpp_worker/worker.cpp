// A probe, not part of the evaluator: SUMO driven from C++ (libsumocpp from the eclipse-sumo wheel)
// in its own process, one tick per hand-over through a shared-memory flag, with no Python on its
// core.  bench/bench_cpp_worker.py builds and runs it; see there.
//   usage: worker SUMO_BINARY SUMOCFG FLAGS_FILE EDGES_FILE POSES_FILE SEED STEP_S LENGTH WIDTH HEIGHT
// EDGES_FILE: the ego's route edges (one line), then its first lane's index.
// POSES_FILE: per tick "front_x front_y sumo_angle" of the ego's recorded path.
// flags[0]: the evaluator's tick counter (go); flags[1]: 1 once set up; flags[2]: ticks done.
#include <libsumo/libsumo.h>
#include <sys/mman.h>
#include <fcntl.h>
#include <unistd.h>
#include <array>
#include <fstream>
#include <sstream>
#include <cstdio>
#include <chrono>
#include <string>
using namespace libsumo;
int main(int argc, char** argv) {
    std::string sumo = argv[1], cfg = argv[2];
    int fd = open(argv[3], O_RDWR);
    volatile unsigned char* flags = (unsigned char*)mmap(nullptr, 4096, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    std::ifstream ef(argv[4]); std::string line; std::getline(ef, line); std::istringstream es(line);
    std::vector<std::string> edges; std::string e; while (es >> e) edges.push_back(e);
    std::string lane; std::getline(ef, lane);
    std::ifstream pf(argv[5]); std::vector<std::array<double,3>> poses; double a, b, c;
    while (pf >> a >> b >> c) poses.push_back({a, b, c});
    Simulation::start({sumo, "-c", cfg, "--seed", argv[6], "--step-length", argv[7], "--no-step-log", "true", "--no-warnings", "true",
                       "--duration-log.disable", "true", "--collision.action", "none"});
    Simulation::step();
    VehicleType::copy("DEFAULT_VEHTYPE", "ego_t"); VehicleType::setVehicleClass("ego_t", "passenger");
    VehicleType::setLength("ego_t", std::stod(argv[8])); VehicleType::setWidth("ego_t", std::stod(argv[9]));
    VehicleType::setHeight("ego_t", std::stod(argv[10]));
    Route::add("ego_r", edges);
    Vehicle::add("ego", "ego_r", "ego_t", "now", lane, "base", "0", "current", "max");
    Vehicle::setSpeedMode("ego", 0); Vehicle::setLaneChangeMode("ego", 0);
    Vehicle::moveToXY("ego", "", -1, poses[0][0], poses[0][1], poses[0][2], 2, 5.0);
    std::vector<int> vv = {VAR_POSITION3D, VAR_ANGLE, VAR_SPEED, VAR_TYPE, VAR_LANE_ID, VAR_LANEPOSITION, VAR_SIGNALS};
    std::vector<int> pv = {VAR_POSITION3D, VAR_ANGLE, VAR_SPEED, VAR_TYPE, VAR_LANE_ID, VAR_LANEPOSITION, VAR_VEHICLE};
    Vehicle::subscribeContext("ego", CMD_GET_VEHICLE_VARIABLE, 60.0, vv);
    Vehicle::subscribeContext("ego", CMD_GET_PERSON_VARIABLE, 60.0, pv);
    Simulation::step();
    unsigned char want = 0; double stepsum = 0; size_t n = 0, total = 0;
    flags[1] = 1;  // ready
    for (size_t t = 1; t < poses.size(); ++t) {
        want = (unsigned char)(want + 1);
        while (flags[0] != want) {}
        Vehicle::moveToXY("ego", "", -1, poses[t][0], poses[t][1], poses[t][2], 2, 5.0);
        auto t0 = std::chrono::steady_clock::now();
        Simulation::step();
        stepsum += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        auto res = Vehicle::getContextSubscriptionResults("ego");
        total += res.size(); ++n;
        flags[2] = (unsigned char)(flags[2] + 1);
    }
    FILE* out = fopen((std::string(argv[3]) + ".txt").c_str(), "w");  // what the probe reads back
    fprintf(out, "%.9f %.3f\n", stepsum / n, (double)total / n);
    fclose(out);
    Simulation::close();
}
