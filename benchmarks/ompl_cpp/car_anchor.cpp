// The fair OMPL anchor for rpnn's car planners (issue #27 item 6): OMPL's own C++ RRT* and
// BIT* in its DubinsStateSpace / ReedsSheppStateSpace with a compiled grid validity checker,
// built against the system OMPL (Debian's libompl-dev). Driven by
// benchmarks/ompl_cpp_anchor.py; built by build.sh.
//
// Modes (one per process; see "Seeding" for why a planning run is one process):
//
//   car_anchor check MAP --fp KIND,FRONT,BACK,HW [--repeat K]
//       Poses "x y theta" on stdin, one per line. Prints one line of '1' (free) / '0'
//       per pose, in order, then a line "ns_per_check <float>" (the mean over K passes).
//   car_anchor segments MAP --radius R --reverse 0|1 --fp ... --check-step DS
//       Pose pairs "x1 y1 t1 x2 y2 t2" on stdin. For each, prints "d n" where d is the
//       space's distance and n the number of states OMPL's own motion validator asked the
//       validity checker about (-1 when the motion is not free): the resolution test.
//   car_anchor plan MAP --planner rrtstar|bitstar --start X,Y,T --goal X,Y,T --radius R
//       --reverse 0|1 --fp ... --check-step DS --seed N --time-limit S --target C
//       --range STEP --goal-radius GR --rewire F --batch B [--max-iterations N]
//       One JSON object on stdout: the run's record (see write_record).
//
// MAP is "rpnn-occ H W\n" followed by H*W bytes, row-major, nonzero = obstacle.
//
// The validity rule is rpnn's (src/rpnn/geometry/footprint.py, docs/architecture.md
// Conventions 2): a pose (x, y, theta) -- cell units, y down the rows, theta from +x towards
// +y -- is free iff the closed footprint lies strictly inside (0, W) x (0, H) and touches no
// occupied closed cell square. The functions below are that module's kernels operation for
// operation (same order, no FMA contraction: build.sh passes -ffp-contract=off), so the two
// agree bit for bit, near-contact poses included (tests/test_ompl_cpp_anchor.py).

#include <ompl/base/Goal.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cxxabi.h>
#include <chrono>
#include <cmath>
#include <csetjmp>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

// ------------------------------------------------------------------ the grid and the rule

struct Grid {
    int h = 0, w = 0;
    std::vector<std::uint8_t> occ;
    bool at(int r, int c) const { return occ[static_cast<std::size_t>(r) * w + c] != 0; }
};

static Grid read_grid(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open map " + path);
    std::string magic;
    Grid g;
    in >> magic >> g.h >> g.w;
    if (magic != "rpnn-occ" || g.h <= 0 || g.w <= 0)
        throw std::runtime_error(path + ": not an 'rpnn-occ H W' map");
    in.get();  // the newline after the header
    g.occ.resize(static_cast<std::size_t>(g.h) * g.w);
    in.read(reinterpret_cast<char *>(g.occ.data()), static_cast<std::streamsize>(g.occ.size()));
    if (in.gcount() != static_cast<std::streamsize>(g.occ.size()))
        throw std::runtime_error(path + ": fewer than H*W cells");
    return g;
}

// Footprint::kernel_params(): kind 0 = disc (front = centre ahead, hw = radius), 1 = rectangle
// spanning -back .. front along the heading and -hw .. hw across it.
struct Footprint {
    int kind = 1;
    double front = 0, back = 0, hw = 0;
};

static bool rectangle_is_free(const Grid &g, double front, double back, double hw, double x,
                              double y, double c, double s) {
    const int h = g.h, w = g.w;
    const double m = 0.5 * (front - back);
    const double a = 0.5 * (front + back);
    const double ac = std::fabs(c), as = std::fabs(s);
    const double bx = x + m * c, by = y + m * s;
    const double ex = a * ac + hw * as;
    const double ey = a * as + hw * ac;
    const double xmin = bx - ex, xmax = bx + ex, ymin = by - ey, ymax = by + ey;
    if (!(xmin > 0.0 && ymin > 0.0 && xmax < w && ymax < h)) return false;
    const int c0 = std::max(static_cast<int>(std::ceil(xmin)) - 1, 0);
    const int c1 = std::min(static_cast<int>(std::floor(xmax)), w - 1);
    const int r0 = std::max(static_cast<int>(std::ceil(ymin)) - 1, 0);
    const int r1 = std::min(static_cast<int>(std::floor(ymax)), h - 1);
    const double e = 0.5 * (ac + as);
    for (int r = r0; r <= r1; ++r) {
        const double dy = r + 0.5 - y;
        for (int col = c0; col <= c1; ++col) {
            if (!g.at(r, col)) continue;
            const double dx = col + 0.5 - x;
            const double du = dx * c + dy * s;
            const double dv = dy * c - dx * s;
            if (du - e > front || du + e < -back || dv - e > hw || dv + e < -hw) continue;
            return false;
        }
    }
    return true;
}

static bool disc_is_free(const Grid &g, double ahead, double radius, double x, double y,
                         double c, double s) {
    const int h = g.h, w = g.w;
    const double cx = x + ahead * c, cy = y + ahead * s;
    if (!(cx - radius > 0.0 && cy - radius > 0.0 && cx + radius < w && cy + radius < h))
        return false;
    const int c0 = std::max(static_cast<int>(std::ceil(cx - radius)) - 1, 0);
    const int c1 = std::min(static_cast<int>(std::floor(cx + radius)), w - 1);
    const int r0 = std::max(static_cast<int>(std::ceil(cy - radius)) - 1, 0);
    const int r1 = std::min(static_cast<int>(std::floor(cy + radius)), h - 1);
    const double r2 = radius * radius;
    for (int r = r0; r <= r1; ++r) {
        const double py = std::min(std::max(cy, static_cast<double>(r)), r + 1.0);
        const double dy2 = (cy - py) * (cy - py);
        if (dy2 > r2) continue;
        for (int col = c0; col <= c1; ++col) {
            if (!g.at(r, col)) continue;
            const double px = std::min(std::max(cx, static_cast<double>(col)), col + 1.0);
            if (dy2 + (cx - px) * (cx - px) <= r2) return false;
        }
    }
    return true;
}

static bool pose_is_free(const Grid &g, const Footprint &fp, double x, double y, double theta) {
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(theta))) return false;
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    if (fp.kind == 0) return disc_is_free(g, fp.front, fp.hw, x, y, c, s);
    return rectangle_is_free(g, fp.front, fp.back, fp.hw, x, y, c, s);
}

// ------------------------------------------------------------------ OMPL's space

// OMPL 1.5.2's SE(2) spaces inherit CompoundStateSpace::validSegmentCount, the maximum of the
// x-y part's ceil(|dxy| / L_xy) and the heading part's ceil(|dtheta| / L_so2): on a U-turn
// motion that is about 4x the checks of ceil(arc length / L) (measured: 456 against 117 on a
// 35-cell Dubins U-turn), and it depends on the chord, not the curve. rpnn's car kernel and
// the Python rows (OMPL 2.0.1, whose SE(2) spaces count by arc length) check ceil(d / ds)
// states per motion, so this space counts as OMPL's base StateSpace does: ceil(distance /
// longest valid segment). The validator is still OMPL's own (Dubins/ReedsSheppMotionValidator,
// installed by SpaceInformation), which interpolates uniformly in arc length.
template <class Base>
class ArcLengthSpace : public Base {
public:
    using Base::Base;
    unsigned int validSegmentCount(const ob::State *a, const ob::State *b) const override {
        return ob::StateSpace::validSegmentCount(a, b);
    }
    // counted: OMPL's planning time in these spaces is mostly steering distances
    double distance(const ob::State *a, const ob::State *b) const override {
        ++distances;
        return Base::distance(a, b);
    }
    mutable std::uint64_t distances = 0;
};

struct Space {
    ob::StateSpacePtr space;
    ob::SpaceInformationPtr si;
    double longest = 0;
    std::uint64_t *checks = nullptr;
};

static std::uint64_t distance_calls(const ob::StateSpacePtr &space) {
    if (auto d = std::dynamic_pointer_cast<ArcLengthSpace<ob::DubinsStateSpace>>(space))
        return d->distances;
    if (auto r = std::dynamic_pointer_cast<ArcLengthSpace<ob::ReedsSheppStateSpace>>(space))
        return r->distances;
    return 0;
}

static Space make_space(const Grid &g, const Footprint &fp, double radius, bool reverse,
                        double check_step, std::uint64_t *checks) {
    Space out;
    if (reverse)
        out.space = std::make_shared<ArcLengthSpace<ob::ReedsSheppStateSpace>>(radius);
    else
        out.space = std::make_shared<ArcLengthSpace<ob::DubinsStateSpace>>(radius);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, 0.0);
    bounds.setHigh(0, static_cast<double>(g.w));
    bounds.setLow(1, 0.0);
    bounds.setHigh(1, static_cast<double>(g.h));
    out.space->as<ob::SE2StateSpace>()->setBounds(bounds);
    // L = fraction * getMaximumExtent() (the compound extent hypot(W, H) + pi / 2), a hair
    // under check_step after rounding, so ceil(d / L) = ceil(d / check_step) but at exact
    // multiples: the Python rows' choice.
    out.space->setLongestValidSegmentFraction(check_step / out.space->getMaximumExtent() *
                                              (1.0 - 1e-12));
    out.si = std::make_shared<ob::SpaceInformation>(out.space);
    const Grid *gp = &g;
    const Footprint f = fp;
    out.si->setStateValidityChecker([gp, f, checks](const ob::State *st) {
        ++*checks;
        const auto *s = st->as<ob::SE2StateSpace::StateType>();
        return pose_is_free(*gp, f, s->getX(), s->getY(), s->getYaw());
    });
    out.si->setup();
    out.longest = out.space->getLongestValidSegmentLength();
    if (!(out.longest <= check_step))
        throw std::runtime_error("OMPL's longest valid segment exceeds the check step");
    out.checks = checks;
    return out;
}

static void set_pose(ob::State *st, const double p[3]) {
    auto *s = st->as<ob::SE2StateSpace::StateType>();
    s->setX(p[0]);
    s->setY(p[1]);
    s->setYaw(p[2]);
}

struct Pose {
    double x, y, t;
};

static Pose read_state(const ob::State *st) {
    const auto *s = st->as<ob::SE2StateSpace::StateType>();
    return {s->getX(), s->getY(), s->getYaw()};
}

// ------------------------------------------------------------------ the planners

// RRT*'s goal: the poses within steering length `radius` of the goal pose whose curve to it
// is free (checked by the same motion validator); a state inside whose curve is blocked is
// put just outside. The only sample is the goal pose. As the Python rows' CurveGoal.
class CurveGoal : public ob::GoalSampleableRegion {
public:
    CurveGoal(const ob::SpaceInformationPtr &si, const ob::State *goal, double radius)
        : ob::GoalSampleableRegion(si), goal_(si->allocState()), r_(radius),
          outside_(radius * (1.0 + 1e-9) + 1e-9) {
        si->copyState(goal_, goal);
        setThreshold(radius);
    }
    ~CurveGoal() override { si_->freeState(goal_); }
    double distanceGoal(const ob::State *st) const override {
        double d = si_->distance(st, goal_);
        if (d <= r_ && !si_->checkMotion(st, goal_)) d = outside_;
        return d;
    }
    void sampleGoal(ob::State *st) const override { si_->copyState(st, goal_); }
    unsigned int maxSampleCount() const override { return 1; }

private:
    ob::State *goal_;
    double r_, outside_;
};

// RRT* with its best goal vertex readable (the complete path is that vertex's path plus the
// curve to the goal pose, as the Python rows read it through PlannerData).
class TrackedRRTstar : public og::RRTstar {
public:
    using og::RRTstar::RRTstar;
    std::vector<Pose> best_path() const {
        std::vector<Pose> out;
        for (const Motion *m = bestGoalMotion_; m != nullptr; m = m->parent)
            out.push_back(read_state(m->state));
        std::reverse(out.begin(), out.end());
        return out;
    }
    std::size_t vertices() const { return nn_ ? nn_->size() : 0; }
    std::string nn_type() const {
        if (!nn_) return "";
        int status = 0;
        char *name = abi::__cxa_demangle(typeid(*nn_).name(), nullptr, nullptr, &status);
        std::string out = status == 0 ? name : typeid(*nn_).name();
        std::free(name);
        return out;
    }
};

struct Args {
    std::map<std::string, std::string> kv;
    std::string get(const std::string &k, const char *def = nullptr) const {
        auto it = kv.find(k);
        if (it != kv.end()) return it->second;
        if (def) return def;
        throw std::runtime_error("missing --" + k);
    }
    double num(const std::string &k, const char *def = nullptr) const {
        return std::strtod(get(k, def).c_str(), nullptr);
    }
};

static std::vector<double> numbers(const std::string &text, std::size_t n, const char *what) {
    std::vector<double> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) out.push_back(std::strtod(item.c_str(), nullptr));
    if (out.size() != n) throw std::runtime_error(std::string("--") + what + " needs " +
                                                  std::to_string(n) + " comma-separated numbers");
    return out;
}

static Footprint read_fp(const Args &a) {
    auto v = numbers(a.get("fp"), 4, "fp");
    Footprint fp;
    fp.kind = static_cast<int>(v[0]);
    fp.front = v[1];
    fp.back = v[2];
    fp.hw = v[3];
    return fp;
}

static void put_num(std::ostream &o, double v) {
    if (!std::isfinite(v)) {
        o << "null";
        return;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    o << buf;
}

static double path_length(const ob::SpaceInformationPtr &si, const std::vector<Pose> &poses) {
    ob::State *a = si->allocState(), *b = si->allocState();
    double total = 0;
    for (std::size_t i = 1; i < poses.size(); ++i) {
        const double p[3] = {poses[i - 1].x, poses[i - 1].y, poses[i - 1].t};
        const double q[3] = {poses[i].x, poses[i].y, poses[i].t};
        set_pose(a, p);
        set_pose(b, q);
        total += si->distance(a, b);
    }
    si->freeState(a);
    si->freeState(b);
    return total;
}

static sigjmp_buf g_crash;
static void on_abort(int) { siglongjmp(g_crash, 1); }

// Seeding: OMPL 1.5.2's RNG::setSeed only takes effect before the first generator exists
// ("Random number generation already started. Changing seed now will not lead to
// deterministic sampling." otherwise, measured), so every planning run is its own process and
// sets the seed first thing.
static int plan(const Args &a) {
    const std::string planner_name = a.get("planner");
    const bool bit = planner_name == "bitstar";
    if (!bit && planner_name != "rrtstar") throw std::runtime_error("--planner rrtstar|bitstar");
    const auto seed = static_cast<std::uint_fast32_t>(std::strtoull(a.get("seed").c_str(),
                                                                    nullptr, 10));
    ompl::RNG::setSeed(seed);
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);

    const Grid g = read_grid(a.get("map"));
    const Footprint fp = read_fp(a);
    const double radius = a.num("radius"), check_step = a.num("check-step");
    const bool reverse = a.get("reverse") == "1";
    std::uint64_t checks = 0;
    Space sp = make_space(g, fp, radius, reverse, check_step, &checks);
    auto si = sp.si;
    const auto start_v = numbers(a.get("start"), 3, "start");
    const auto goal_v = numbers(a.get("goal"), 3, "goal");
    ob::State *start = si->allocState(), *goal = si->allocState();
    set_pose(start, start_v.data());
    set_pose(goal, goal_v.data());
    const Pose goal_pose{goal_v[0], goal_v[1], goal_v[2]};

    const double limit = a.num("time-limit");
    const double target = a.num("target", "nan");
    const double step = a.num("range"), goal_radius = a.num("goal-radius");
    const double rewire = a.num("rewire");
    const auto per_batch = static_cast<unsigned int>(a.num("batch", "100"));
    const auto max_iter = static_cast<unsigned long>(a.num("max-iterations", "1000000"));

    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(start);
    if (bit) {
        auto gs = std::make_shared<ob::GoalState>(si);
        gs->setState(goal);
        gs->setThreshold(goal_radius);
        pdef->setGoal(gs);
    } else {
        pdef->setGoal(std::make_shared<CurveGoal>(si, goal, goal_radius));
    }
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    if (std::isfinite(target)) {
        // RRT*'s cost is its goal vertex's; the curve to the goal pose (<= goal radius) is extra
        const double slack = bit ? 0.0 : goal_radius;
        objective->setCostThreshold(ob::Cost(std::max(target - slack, 0.0)));
    }
    pdef->setOptimizationObjective(objective);

    std::shared_ptr<TrackedRRTstar> rrt;
    std::shared_ptr<og::BITstar> bitp;
    ob::PlannerPtr planner;
    unsigned long budget;
    if (bit) {
        bitp = std::make_shared<og::BITstar>(si, "BITstar");
        bitp->setUseKNearest(false);
        bitp->setRewireFactor(rewire);
        bitp->setSamplesPerBatch(per_batch);
        planner = bitp;
        budget = std::max(max_iter / per_batch, 1UL);
    } else {
        rrt = std::make_shared<TrackedRRTstar>(si);
        rrt->setRange(step);
        rrt->setGoalBias(0.0);
        rrt->setKNearest(true);
        rrt->setRewireFactor(rewire);
        planner = rrt;
        budget = max_iter;
    }
    planner->setProblemDefinition(pdef);
    planner->setup();

    // The termination tracker of the Python rows, in C++: looked at before every iteration
    // (RRT*: a sample; BIT*: an edge or a batch), it watches the best cost and stops at the
    // target, the iteration budget, or the time limit once one iteration is in.
    const double stop_cost = std::isfinite(target) ? target : -std::numeric_limits<double>::infinity();
    double last_ompl = std::numeric_limits<double>::infinity();
    double best = std::numeric_limits<double>::infinity();
    std::vector<Pose> best_path;
    double first_time = NAN, reached_time = NAN;
    unsigned long first_samples = 0;
    bool reached = false;
    std::vector<std::pair<double, double>> trace;
    auto samples = [&]() -> unsigned long {
        if (bit) return std::min<unsigned long>(bitp->numBatches(), budget) * per_batch;
        return rrt->numIterations();
    };
    const auto t0 = Clock::now();
    auto observe = [&](double now) {
        const double c = bit ? bitp->bestCost().value() : rrt->bestCost().value();
        if (!std::isfinite(c) || c == last_ompl) return;
        last_ompl = c;
        double full = c;
        std::vector<Pose> path;
        if (!bit) {
            path = rrt->best_path();
            const Pose &e = path.back();
            if (!(e.x == goal_pose.x && e.y == goal_pose.y && e.t == goal_pose.t))
                path.push_back(goal_pose);
            full = path_length(si, path);
        }
        if (!(full < best)) return;
        best = full;
        best_path = std::move(path);
        if (std::isnan(first_time)) {
            first_time = now;
            first_samples = samples();
        }
        trace.emplace_back(now, full);
        if (full <= stop_cost) {
            reached = true;
            reached_time = now;
        }
    };
    auto elapsed = [&]() { return std::chrono::duration<double>(Clock::now() - t0).count(); };
    ob::PlannerTerminationCondition ptc([&]() {
        const double now = elapsed();
        observe(now);
        const unsigned long n = bit ? bitp->numBatches() : rrt->numIterations();
        const bool over = bit ? n > budget : n >= budget;
        const bool late = n > 0 && now > limit;
        return reached || over || late;
    });
    // Debian builds libompl with its assertions on, and 1.5.2's Dubins words assert a
    // tolerance (DUBINS_EPS) that near-degenerate pairs miss once in some millions of
    // distances: abort() mid-run. The run is then ended there (a crashed run: "crashed" in
    // the record, its best path so far kept, never counted as reaching the target) rather
    // than lost; a second assertion while reading the result aborts for good.
    std::signal(SIGABRT, on_abort);
    volatile bool crashed = false;
    if (sigsetjmp(g_crash, 1) == 0)
        planner->solve(ptc);
    else
        crashed = true;
    std::signal(SIGABRT, SIG_DFL);
    const double time_s = elapsed();
    if (!crashed) observe(time_s);  // a change in the very last iteration

    std::vector<Pose> poses;
    double cost = std::numeric_limits<double>::infinity();
    if (bit) {
        if (!crashed && pdef->hasExactSolution()) {
            auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
            for (std::size_t i = 0; i < path->getStateCount(); ++i)
                poses.push_back(read_state(path->getState(i)));
            const Pose &e = poses.back();
            if (std::hypot(e.x - goal_pose.x, e.y - goal_pose.y) <= 1e-9 &&
                std::fabs(e.t - goal_pose.t) <= 1e-9) {
                poses.back() = goal_pose;
                cost = path_length(si, poses);
            } else {
                poses.clear();
            }
        }
    } else if (!best_path.empty()) {
        poses = best_path;
        cost = best;
    }
    std::size_t vertices = 0;
    if (!bit) {
        vertices = rrt->vertices();
    } else if (!crashed) {
        ob::PlannerData pd(si);
        planner->getPlannerData(pd);
        vertices = pd.numVertices();
    }
    const std::string nn_name = bit ? "BIT*'s own queues" : rrt->nn_type();

    std::ostream &o = std::cout;
    o << "{\"planner\": \"" << planner_name << "\", \"ompl_seed\": " << ompl::RNG::getSeed()
      << ", \"ompl_version\": \"" << OMPL_MAJOR_VERSION << '.' << OMPL_MINOR_VERSION << '.'
      << OMPL_PATCH_VERSION << "\", \"solved\": " << (poses.empty() ? "false" : "true")
      << ", \"reached\": " << (reached ? "true" : "false") << ", \"cost\": ";
    put_num(o, cost);
    o << ", \"time_s\": ";
    put_num(o, time_s);
    o << ", \"first_solution_s\": ";
    put_num(o, first_time);
    o << ", \"reached_s\": ";
    put_num(o, reached_time);
    o << ", \"first_solution_samples\": " << first_samples << ", \"samples\": " << samples()
      << ", \"vertices\": " << vertices << ", \"crashed\": " << (crashed ? "true" : "false")
      << ", \"state_checks\": " << checks << ", \"motion_checks\": "
      << (si->getMotionValidator()->getValidMotionCount() +
          si->getMotionValidator()->getInvalidMotionCount())
      << ", \"distance_calls\": " << distance_calls(sp.space) << ", \"nn_structure\": \""
      << nn_name << "\", \"longest_valid_segment\": ";
    put_num(o, sp.longest);
    o << ", \"rewire_factor\": ";
    put_num(o, rewire);
    o << ", \"trace\": [";
    for (std::size_t i = 0; i < trace.size(); ++i) {
        o << (i ? ", [" : "[");
        put_num(o, trace[i].first);
        o << ", ";
        put_num(o, trace[i].second);
        o << "]";
    }
    o << "], \"poses\": [";
    for (std::size_t i = 0; i < poses.size(); ++i) {
        o << (i ? ", [" : "[");
        put_num(o, poses[i].x);
        o << ", ";
        put_num(o, poses[i].y);
        o << ", ";
        put_num(o, poses[i].t);
        o << "]";
    }
    o << "]}\n";
    if (crashed) {  // the planner's state is not to be trusted, nor its destructors
        o.flush();
        std::_Exit(0);
    }
    si->freeState(start);
    si->freeState(goal);
    return 0;
}

static int check(const Args &a) {
    const Grid g = read_grid(a.get("map"));
    const Footprint fp = read_fp(a);
    const long repeat = std::max(1L, static_cast<long>(a.num("repeat", "1")));
    std::vector<double> p;
    double x, y, t;
    while (std::cin >> x >> y >> t) {
        p.push_back(x);
        p.push_back(y);
        p.push_back(t);
    }
    const std::size_t n = p.size() / 3;
    std::string out(n, '0');
    const auto t0 = Clock::now();
    long free_count = 0;  // used, so the timed passes cannot be optimised away
    for (long k = 0; k < repeat; ++k)
        for (std::size_t i = 0; i < n; ++i) {
            const bool ok = pose_is_free(g, fp, p[3 * i], p[3 * i + 1], p[3 * i + 2]);
            free_count += ok;
            if (k == 0) out[i] = ok ? '1' : '0';
        }
    const double ns = std::chrono::duration<double, std::nano>(Clock::now() - t0).count() /
                      static_cast<double>(std::max<std::size_t>(n, 1) * repeat);
    std::cout << out << "\nns_per_check " << ns << "\nfree " << free_count << "\n";
    return 0;
}

static int segments(const Args &a) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const Grid g = read_grid(a.get("map"));
    const Footprint fp = read_fp(a);
    std::uint64_t checks = 0;
    Space sp = make_space(g, fp, a.num("radius"), a.get("reverse") == "1", a.num("check-step"),
                          &checks);
    ob::State *s1 = sp.si->allocState(), *s2 = sp.si->allocState();
    double v[6];
    while (std::cin >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5]) {
        set_pose(s1, v);
        set_pose(s2, v + 3);
        checks = 0;
        const bool ok = sp.si->checkMotion(s1, s2);
        std::cout << std::setprecision(17) << sp.si->distance(s1, s2) << ' '
                  << (ok ? static_cast<long long>(checks) : -1) << '\n';
    }
    sp.si->freeState(s1);
    sp.si->freeState(s2);
    return 0;
}

int main(int argc, char **argv) {
    if (argc < 3) {
        std::cerr << "usage: car_anchor check|segments|plan MAP [--key value ...]\n";
        return 2;
    }
    Args a;
    const std::string mode = argv[1];
    a.kv["map"] = argv[2];
    for (int i = 3; i + 1 < argc; i += 2) {
        if (std::strncmp(argv[i], "--", 2) != 0) {
            std::cerr << "car_anchor: expected --key value, got " << argv[i] << "\n";
            return 2;
        }
        a.kv[argv[i] + 2] = argv[i + 1];
    }
    try {
        if (mode == "check") return check(a);
        if (mode == "segments") return segments(a);
        if (mode == "plan") return plan(a);
        std::cerr << "car_anchor: unknown mode " << mode << " (check, segments, plan)\n";
    } catch (const std::exception &e) {
        std::cerr << "car_anchor: " << e.what() << "\n";
    }
    return 2;
}
