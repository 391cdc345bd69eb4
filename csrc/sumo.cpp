// libsumo (SUMO's in-process C++ API) behind a narrow extern "C" surface for src/sim/libsumo.rs.
//
// Every function catches every C++ exception (libsumo throws libsumo::TraCIException and
// std::exceptions; ProcessError derives from std::runtime_error) and returns it as a malloc'd
// string that the caller frees with planmae_sumo_free; NULL means success. Strings handed back
// (vehicle lists, links) are malloc'd too. libsumo holds one global simulation per process: the
// Rust side serialises every call through one mutex.
#include <libsumo/libsumo.h>

#include <cstdlib>
#include <cstring>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

namespace {

char* dup(const std::string& s) {
    char* p = static_cast<char*>(std::malloc(s.size() + 1));
    if (p != nullptr) {
        std::memcpy(p, s.c_str(), s.size() + 1);
    }
    return p;
}

template <typename F>
char* guarded(F&& f) {
    try {
        f();
        return nullptr;
    } catch (const std::exception& e) {  // libsumo's TraCIException is a runtime_error
        return dup(std::string("SUMO: ") + e.what());
    } catch (...) {
        return dup("SUMO: unknown C++ exception");
    }
}

}  // namespace

extern "C" {

void planmae_sumo_free(char* p) { std::free(p); }

/// Starts a simulation with SUMO's command-line options (without the program name).
char* planmae_sumo_load(const char* const* args, int n) {
    return guarded([&] {
        std::vector<std::string> v;
        for (int i = 0; i < n; ++i) {
            v.emplace_back(args[i]);
        }
        libsumo::Simulation::load(v);
    });
}

char* planmae_sumo_close() {
    return guarded([] {
        if (libsumo::Simulation::isLoaded()) {
            libsumo::Simulation::close();
        }
    });
}

char* planmae_sumo_step(double* time) {
    return guarded([&] {
        libsumo::Simulation::step();
        *time = libsumo::Simulation::getTime();
    });
}

/// Every vehicle in the network: `ids` and `lanes` '\n'-separated (one line per vehicle, the
/// lane empty when off the network), `classes` likewise (vClass), `data` 6 doubles a vehicle:
/// front-bumper x, y (m), SUMO angle (deg, 0 = north, clockwise), speed (m/s), length, width.
char* planmae_sumo_snapshot(char** ids, char** lanes, char** classes, double** data, int* n) {
    *ids = nullptr;
    *lanes = nullptr;
    *classes = nullptr;
    *data = nullptr;
    *n = 0;
    return guarded([&] {
        const std::vector<std::string> list = libsumo::Vehicle::getIDList();
        std::string ids_s, lanes_s, classes_s;
        double* d = static_cast<double*>(std::malloc(sizeof(double) * 6 * (list.size() + 1)));
        if (d == nullptr) {
            throw std::runtime_error("out of memory");
        }
        size_t k = 0;
        try {
            for (const std::string& id : list) {
                const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition(id);
                d[6 * k + 0] = p.x;
                d[6 * k + 1] = p.y;
                d[6 * k + 2] = libsumo::Vehicle::getAngle(id);
                d[6 * k + 3] = libsumo::Vehicle::getSpeed(id);
                d[6 * k + 4] = libsumo::Vehicle::getLength(id);
                d[6 * k + 5] = libsumo::Vehicle::getWidth(id);
                ids_s += id;
                ids_s += '\n';
                lanes_s += libsumo::Vehicle::getLaneID(id);
                lanes_s += '\n';
                classes_s += libsumo::Vehicle::getVehicleClass(id);
                classes_s += '\n';
                ++k;
            }
        } catch (...) {
            std::free(d);
            throw;
        }
        *ids = dup(ids_s);
        *lanes = dup(lanes_s);
        *classes = dup(classes_s);
        *data = d;
        *n = static_cast<int>(k);
    });
}

/// Takes a vehicle away from SUMO's models: no speed or lane-change checks of its own.
char* planmae_sumo_take_control(const char* id) {
    return guarded([&] {
        libsumo::Vehicle::setSpeedMode(id, 0);
        libsumo::Vehicle::setLaneChangeMode(id, 0);
    });
}

/// Places a vehicle's front bumper at (x, y) with a SUMO angle at the next step (keepRoute 2:
/// anywhere, also off the lanes; its lane is the nearest SUMO finds).
char* planmae_sumo_move(const char* id, double x, double y, double angle, double speed) {
    return guarded([&] {
        libsumo::Vehicle::moveToXY(id, "", -1, x, y, angle, 2);
        libsumo::Vehicle::setPreviousSpeed(id, speed);
    });
}

/// Every signal-controlled link with its current state: one line "fromLane viaLane state" per
/// link (state is SUMO's character: r, y, g, G, s, u, o, O).
char* planmae_sumo_signals(char** out) {
    *out = nullptr;
    return guarded([&] {
        std::string s;
        for (const std::string& tls : libsumo::TrafficLight::getIDList()) {
            const std::string state = libsumo::TrafficLight::getRedYellowGreenState(tls);
            const auto links = libsumo::TrafficLight::getControlledLinks(tls);
            for (size_t i = 0; i < links.size() && i < state.size(); ++i) {
                for (const libsumo::TraCILink& l : links[i]) {
                    s += l.fromLane;
                    s += ' ';
                    s += l.viaLane.empty() ? std::string("-") : l.viaLane;
                    s += ' ';
                    s += state[i];
                    s += '\n';
                }
            }
        }
        *out = dup(s);
    });
}

/// Every traffic light's current state string, one line "tlsID state" per light (character k
/// is the signal of the light's link k, as in SUMO's tls output).
char* planmae_sumo_light_states(char** out) {
    *out = nullptr;
    return guarded([&] {
        std::string s;
        for (const std::string& tls : libsumo::TrafficLight::getIDList()) {
            s += tls;
            s += ' ';
            s += libsumo::TrafficLight::getRedYellowGreenState(tls);
            s += '\n';
        }
        *out = dup(s);
    });
}

}  // extern "C"
