// The SUMO worker: SUMO driven through libsumo's C++ library in a process of its own, so that
// no Python runs on SUMO's core between two steps (README, "SUMO in a worker process").
// ctxdrive_sumo/sim/worker.py compiles it on first use against the eclipse-sumo wheel's
// headers and libsumocpp, starts it, and is its only client; the session logic stays in Python.
//
//   usage: worker REQUEST_FD REPLY_FD FLAGS_FD
//
// A message (both ways) is a 4-byte native-endian length and that many bytes, on a pipe.  After
// writing one, the writer bumps its byte of the shared page FLAGS_FD (flags[0]: requests,
// flags[1]: replies); the reader spins on that byte for up to SPIN before it blocks in read(),
// so a hand-over costs no wake-up while both sides are busy.  The data itself always goes
// through the pipe, whose system calls order memory on any CPU; the flag is only the hint.
//
// A request is a command letter and fields separated by US (0x1f); a reply is 'K' and its data,
// or 'E' and an error message (the command failed; the worker goes on).  Floats are written
// as the shortest text that reads back as the same double (as Python's repr), and read with
// strtod, so every value is the one libsumo has: the worker gives the same simulation as
// libsumo in Python.
#include <libsumo/libsumo.h>

#include <sys/mman.h>
#include <unistd.h>

#include <charconv>
#include <cerrno>
#include <csignal>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

using namespace libsumo;

namespace {

constexpr char US = '\x1f', RS = '\x1e';
constexpr auto SPIN = std::chrono::milliseconds(10);
using Clock = std::chrono::steady_clock;
using Fields = std::vector<std::string>;

int in_fd = -1, out_fd = -1;
volatile unsigned char* flags = nullptr;
unsigned char requests = 0, replies = 0;

inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#elif defined(__aarch64__)
    asm volatile("yield");
#endif
}

bool read_exact(char* buf, size_t n) {
    while (n > 0) {
        ssize_t got = read(in_fd, buf, n);
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) return false;
        buf += got;
        n -= static_cast<size_t>(got);
    }
    return true;
}

void write_all(const std::string& msg) {
    const char* buf = msg.data();
    size_t n = msg.size();
    while (n > 0) {
        ssize_t put = write(out_fd, buf, n);
        if (put < 0 && errno == EINTR) continue;
        if (put <= 0) std::_Exit(3);  // the client is gone
        buf += put;
        n -= static_cast<size_t>(put);
    }
}

// The next request, or false when the client closed its end.
bool next_request(std::string& req) {
    ++requests;
    const auto until = Clock::now() + SPIN;
    for (unsigned i = 1; flags[0] != requests; ++i) {
        if ((i & 1023) == 0 && Clock::now() > until) break;  // block in read() from here on
        relax();
    }
    uint32_t n;
    if (!read_exact(reinterpret_cast<char*>(&n), sizeof n)) return false;
    req.resize(n);
    return read_exact(req.data(), n);
}

void send(char status, const std::string& body) {
    uint32_t n = static_cast<uint32_t>(body.size() + 1);
    std::string msg(reinterpret_cast<const char*>(&n), sizeof n);
    msg += status;
    msg += body;
    write_all(msg);
    flags[1] = ++replies;
}

Fields split(const std::string& s, size_t from) {
    Fields out;
    if (from > s.size()) return out;
    for (size_t end; (end = s.find(US, from)) != std::string::npos; from = end + 1) out.push_back(s.substr(from, end - from));
    out.push_back(s.substr(from));
    return out;
}

double num(const std::string& s) {
    char* end = nullptr;
    double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0') throw std::runtime_error("worker: not a number: '" + s + "'");
    return v;
}

// v as the shortest text that reads back as the same double (%.17g where the library lacks it)
void put(std::string& out, double v) {
    char buf[32];
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
    out.append(buf, static_cast<size_t>(std::to_chars(buf, buf + sizeof buf, v).ptr - buf));
#else
    out.append(buf, static_cast<size_t>(std::snprintf(buf, sizeof buf, "%.17g", v)));
#endif
}

const std::string& str(const TraCIResults& vars, int var) { return static_cast<const TraCIString&>(*vars.at(var)).value; }
double dbl(const TraCIResults& vars, int var) { return static_cast<const TraCIDouble&>(*vars.at(var)).value; }
const TraCIPosition& pos(const TraCIResults& vars, int var) { return static_cast<const TraCIPosition&>(*vars.at(var)); }

// -- the session's state ------------------------------------------------------------------
std::string ego;                    // the vehicle inserted by command A: moved, and its context subscribed
std::set<std::string> types_sent;   // vTypes whose size and class the client has

const std::vector<int> VEHICLE_VARS = {VAR_POSITION3D, VAR_ANGLE, VAR_SPEED, VAR_TYPE, VAR_LANE_ID,
                                       VAR_LANEPOSITION, VAR_SIGNALS};
const std::vector<int> PERSON_VARS = {VAR_POSITION3D, VAR_ANGLE, VAR_SPEED, VAR_TYPE, VAR_LANE_ID,
                                      VAR_LANEPOSITION, VAR_VEHICLE};

// The step's results: own RS actors RS lights RS types, each a list of lines of US-separated
// fields.  own: the ego's "z lane lane_pos" (from the queries when SUMO has it off the network;
// empty when it left the simulation).  actors, in id order, the ego and persons riding in a
// vehicle left out: "id type lane x y z angle speed lane_pos signals" (signals empty for a
// person); lights: "id state"; types: "id vclass length width height", for types not sent before.
std::string results() {
    const SubscriptionResults ctx = Vehicle::getContextSubscriptionResults(ego);
    std::string out;
    out.reserve(4096);
    auto own = ctx.find(ego);
    if (own != ctx.end()) {
        put(out, pos(own->second, VAR_POSITION3D).z);
        out += US;
        out += str(own->second, VAR_LANE_ID);
        out += US;
        put(out, dbl(own->second, VAR_LANEPOSITION));
    } else {
        for (const std::string& vid : Vehicle::getIDList()) {
            if (vid != ego) continue;
            put(out, Vehicle::getPosition3D(ego).z);
            out += US;
            out += Vehicle::getLaneID(ego);
            out += US;
            put(out, Vehicle::getLanePosition(ego));
            break;
        }
    }
    out += RS;
    std::vector<std::string> new_types;
    bool first = true;
    for (const auto& [aid, vars] : ctx) {
        auto riding = vars.find(VAR_VEHICLE);
        bool person = riding != vars.end();
        if (aid == ego || (person && !static_cast<const TraCIString&>(*riding->second).value.empty())) continue;
        const std::string& type = str(vars, VAR_TYPE);
        if (types_sent.insert(type).second) new_types.push_back(type);
        const TraCIPosition& p = pos(vars, VAR_POSITION3D);
        if (!first) out += '\n';
        first = false;
        out += aid;
        out += US;
        out += type;
        out += US;
        out += str(vars, VAR_LANE_ID);
        for (double v : {p.x, p.y, p.z, dbl(vars, VAR_ANGLE), dbl(vars, VAR_SPEED), dbl(vars, VAR_LANEPOSITION)}) {
            out += US;
            put(out, v);
        }
        out += US;
        if (!person) out += std::to_string(static_cast<const TraCIInt&>(*vars.at(VAR_SIGNALS)).value);
    }
    out += RS;
    first = true;
    for (const auto& [tls, vars] : TrafficLight::getAllSubscriptionResults()) {
        if (!first) out += '\n';
        first = false;
        out += tls;
        out += US;
        out += str(vars, TL_RED_YELLOW_GREEN_STATE);
    }
    out += RS;
    first = true;
    for (const std::string& type : new_types) {
        if (!first) out += '\n';
        first = false;
        out += type;
        out += US;
        out += VehicleType::getVehicleClass(type);
        for (double v : {VehicleType::getLength(type), VehicleType::getWidth(type), VehicleType::getHeight(type)}) {
            out += US;
            put(out, v);
        }
    }
    return out;
}

// -- the commands -------------------------------------------------------------------------
// S: start SUMO; fields: its command line.
std::string start(const Fields& f) {
    Simulation::start(f);
    return "";
}

// Y: the ego's vType, unless the scenario has it; fields: id length width height r g b a shape.
std::string ego_type(const Fields& f) {
    for (const std::string& t : VehicleType::getIDList())
        if (t == f.at(0)) return "";
    const std::string& id = f.at(0);
    VehicleType::copy("DEFAULT_VEHTYPE", id);
    VehicleType::setVehicleClass(id, "passenger");
    VehicleType::setLength(id, num(f.at(1)));
    VehicleType::setWidth(id, num(f.at(2)));
    VehicleType::setHeight(id, num(f.at(3)));
    VehicleType::setColor(id, TraCIColor(std::stoi(f.at(4)), std::stoi(f.at(5)), std::stoi(f.at(6)), std::stoi(f.at(7))));
    VehicleType::setShapeClass(id, f.at(8));
    return "";
}

// R: add a route; fields: id, then its edges.
std::string add_route(const Fields& f) {
    Route::add(f.at(0), std::vector<std::string>(f.begin() + 1, f.end()));
    return "";
}

// L: per traffic light, "id x y x y ..." of the ends of the lanes it controls, lanes in id order.
std::string light_stops(const Fields&) {
    std::string out;
    for (const std::string& tls : TrafficLight::getIDList()) {
        if (!out.empty()) out += '\n';
        out += tls;
        const std::vector<std::string> controlled = TrafficLight::getControlledLanes(tls);
        for (const std::string& lane : std::set<std::string>(controlled.begin(), controlled.end())) {
            const TraCIPosition& end = Lane::getShape(lane).value.back();
            out += US;
            put(out, end.x);
            out += US;
            put(out, end.y);
        }
    }
    return out;
}

// P: "id x y" of every vehicle.
std::string positions(const Fields&) {
    std::string out;
    for (const std::string& vid : Vehicle::getIDList()) {
        if (!out.empty()) out += '\n';
        const TraCIPosition p = Vehicle::getPosition(vid);
        out += vid;
        out += US;
        put(out, p.x);
        out += US;
        put(out, p.y);
    }
    return out;
}

// D: remove the vehicles named.
std::string remove(const Fields& f) {
    for (const std::string& vid : f) Vehicle::remove(vid);
    return "";
}

// A: insert the ego, SUMO's speed and lane-change control off; fields: id route type depart_lane.
std::string add_ego(const Fields& f) {
    Vehicle::add(f.at(0), f.at(1), f.at(2), "now", f.at(3), "base", "0", "current", "max");
    ego = f[0];
    Vehicle::setSpeedMode(ego, 0);
    Vehicle::setLaneChangeMode(ego, 0);
    return "";
}

// C: subscribe the vehicles and persons around the ego; fields: radius.
std::string subscribe_context(const Fields& f) {
    const double radius = num(f.at(0));
    Vehicle::subscribeContext(ego, CMD_GET_VEHICLE_VARIABLE, radius, VEHICLE_VARS);
    Vehicle::subscribeContext(ego, CMD_GET_PERSON_VARIABLE, radius, PERSON_VARS);
    return "";
}

// U: change the light subscriptions; fields: n_drop, the n_drop lights to drop, the lights to add.
std::string set_lights(const Fields& f) {
    const size_t drop = std::stoul(f.at(0));
    for (size_t i = 1; i < f.size(); ++i) {
        if (i <= drop) TrafficLight::unsubscribe(f[i]);
        else TrafficLight::subscribe(f[i], {TL_RED_YELLOW_GREEN_STATE});
    }
    return "";
}

// T: one tick: move the ego (moveToXY, keepRoute 2; x empty: no move), step, and return the
// results; fields: x y angle match_threshold.
std::string tick(const Fields& f) {
    if (!f.at(0).empty()) Vehicle::moveToXY(ego, "", -1, num(f[0]), num(f.at(1)), num(f.at(2)), 2, num(f.at(3)));
    Simulation::step();
    return results();
}

// B: n bare steps (the benchmark's baseline).
std::string bare(const Fields& f) {
    for (unsigned long i = 0, n = std::stoul(f.at(0)); i < n; ++i) Simulation::step();
    return "";
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s REQUEST_FD REPLY_FD FLAGS_FD\n", argv[0]);
        return 2;
    }
    in_fd = std::atoi(argv[1]);
    out_fd = std::atoi(argv[2]);
    void* page = mmap(nullptr, 4096, PROT_READ | PROT_WRITE, MAP_SHARED, std::atoi(argv[3]), 0);
    if (page == MAP_FAILED) {
        std::perror("worker: mmap");
        return 2;
    }
    flags = static_cast<volatile unsigned char*>(page);
    std::signal(SIGPIPE, SIG_IGN);  // a write to a client that is gone fails, and write_all exits
    std::signal(SIGINT, SIG_IGN);   // Ctrl-C is the client's to handle; it then closes the pipes
    std::string req;
    bool started = false, quit = false;
    while (next_request(req)) {
        const char cmd = req.empty() ? '?' : req[0];
        if (cmd == 'Q') {
            quit = true;
            break;
        }
        const Fields f = split(req, 1);
        try {
            std::string body;
            switch (cmd) {
                case 'S': body = start(f); started = true; break;
                case 'Y': body = ego_type(f); break;
                case 'R': body = add_route(f); break;
                case 'L': body = light_stops(f); break;
                case 'P': body = positions(f); break;
                case 'D': body = remove(f); break;
                case 'A': body = add_ego(f); break;
                case 'C': body = subscribe_context(f); break;
                case 'U': body = set_lights(f); break;
                case 'T': body = tick(f); break;
                case 'B': body = bare(f); break;
                default: throw std::runtime_error(std::string("worker: unknown command '") + cmd + "'");
            }
            send('K', body);
        } catch (const std::exception& exc) {
            send('E', exc.what());
        } catch (...) {
            send('E', "worker: unknown C++ exception");
        }
    }
    if (started) {
        try {
            Simulation::close();
        } catch (const std::exception&) {  // SUMO had already failed: nothing left to release
        }
    }
    if (quit) send('K', "");  // Q: SUMO is closed
    return 0;
}
