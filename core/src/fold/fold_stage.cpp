#include "foldvr/core/fold/fold_stage.h"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <thread>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "foldvr/core/fold/isometric_fold.h"
#include "foldvr/core/fold/sensitivity.h"
#include "foldvr/core/fold/smooth_folded_map.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/atomic_file.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The quads whose folded net has a point outside P (more than a nanometre: rounding at a wall). A Bezier patch lies
// in the convex hull of its net, so where none has, the whole map stays in P (a rectangle).
std::vector<size_t> quadsLeavingTheRoom(const NavMesh& navmesh, const FoldedNetPoints& net, const PhysicalSpace& space) {
    const std::vector<BezierNet> nets = quadNets(navmesh, net);
    std::vector<size_t> out;
    for (size_t f = 0; f < nets.size(); ++f)
        for (const glm::dvec2& p : nets[f].p)
            if (space.distanceOutside(p) > 1e-9) {
                out.push_back(f);
                break;
            }
    return out;
}

// The smoothing's guards of the folding's own constraints: the quads whose net would leave P (a bend pressed against
// a wall), and the quads around a spring pair whose angle change the smoothed net would take past `limitDegrees`
// (and past what the folding itself gives it).
KeepBilinear constraintsKept(const MassSpringSystem& system, const NavMesh& navmesh, const PhysicalSpace& space,
                             const std::vector<glm::dvec2>& folded, double limitDegrees) {
    const std::vector<double> given = pairAngleChanges(system, bilinearNet(navmesh, folded).midpoints);
    return [&system, &navmesh, &space, given, limitDegrees](const FoldedNetPoints& net) {
        std::vector<size_t> quads = quadsLeavingTheRoom(navmesh, net, space);
        const std::vector<double> smoothed = pairAngleChanges(system, net.midpoints);
        for (size_t i = 0; i < system.pairs.size(); ++i)
            if (smoothed[i] > std::max(limitDegrees, given[i]))
                for (int mass : {system.pairs[i].centre, system.pairs[i].a, system.pairs[i].b})
                    for (int face : {system.edges[size_t(mass)].face0, system.edges[size_t(mass)].face1}) quads.push_back(size_t(face));
        return quads;
    };
}

// The isometric M' seen through the mass-spring system: masses at its net's interior-edge points.
FoldReport isometricReport(const MassSpringSystem& system, const PhysicalSpace& space, const IsometricFoldResult& iso,
                           std::vector<glm::dvec2> edgePoints) {
    FoldReport r;
    r.fitted = iso.converged;
    r.iterations = iso.iterations;
    r.problem = iso.problem;
    r.positions = std::move(edgePoints);
    for (const glm::dvec2& p : r.positions) r.maxOutside = std::max(r.maxOutside, space.distanceOutside(p));
    r.pairAngleChange = pairAngleChanges(system, r.positions);
    for (double d : r.pairAngleChange) r.totalAngleChange += d;
    r.springLengthRatio = springLengthRatios(system, r.positions);
    return r;
}

// Per triangle of the isometric folding (two per quad), the direction of the skeleton walk's nearest step
// (walking_gain.h skeletonWalk): where a visitor walks there. A plain scan (a few thousand triangles against a route
// of a few hundred segments runs in well under a second); CGAL's AABB tree would bring its heavy headers into this
// file for no measurable gain.
std::vector<glm::dvec2> walkingDirections(const NavMesh& navmesh, const std::vector<glm::dvec2>& route) {
    std::vector<glm::dvec2> out;
    out.reserve(2 * navmesh.faceCount());
    for (size_t f = 0; f < navmesh.faceCount(); ++f) {
        const auto q = navmesh.faceVertices(int(f));
        for (const std::array<int, 3> tri : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
            const glm::dvec2 c = (navmesh.vertex(tri[0]) + navmesh.vertex(tri[1]) + navmesh.vertex(tri[2])) / 3.0;
            double best = std::numeric_limits<double>::infinity();
            glm::dvec2 direction(0.0);
            for (size_t i = 0; i + 1 < route.size(); ++i) {
                const glm::dvec2 a = route[i], ab = route[i + 1] - a;
                const double ll = glm::dot(ab, ab);
                if (!(ll > 0.0)) continue;
                const double t = std::clamp(glm::dot(c - a, ab) / ll, 0.0, 1.0);
                const double d = glm::length(c - (a + t * ab));
                if (d < best) best = d, direction = ab / std::sqrt(ll);
            }
            out.push_back(direction);
        }
    }
    return out;
}

void measureRun(FoldRun& run, const MassSpringSystem& system, const NavMesh& navmesh, const std::vector<double>& sensitivity,
                const Project& project, const WalkRoutes& routes);
void measureWalkingFigures(FoldRun& run, const NavMesh& navmesh, const Project& project, const WalkRoutes& routes);
void measureOtherFigures(FoldRun& run, const MassSpringSystem& system, const NavMesh& navmesh, const std::vector<double>& sensitivity,
                         const Project& project, const WalkRoutes& routes);

// The folding that keeps walking length is solved from this many starts, M turned by equal steps over P's symmetry
// (a quarter turn in a square room, half a turn otherwise: turns by a symmetry of P start the same problem turned, so
// they reach the same folding turned). Each start reaches another local minimum of the same energy, and the energy
// only stands in for what the visitor gets; the start kept is the one whose middle walk keeps the most length inside
// the detection thresholds (docs/method.md "Several starts"). Four: the starts run side by side on the machine's
// cores; on two cores four cost a fold 2.5-3 times the wall time of one (measured), and the tune loop, which
// refolds from its result, none.
constexpr int kWalkingLengthStarts = 4;

std::vector<double> startTurns(const PhysicalSpace& space) {
    const double period = space.width == space.depth ? M_PI / 2 : M_PI;
    std::vector<double> turns;
    for (int i = 0; i < kWalkingLengthStarts; ++i) turns.push_back(period * i / kWalkingLengthStarts);
    return turns;
}

// The order in which starts are preferred: the middle walk's length inside the thresholds, then the covering walk's
// (two starts that keep the whole middle walk still differ across the paths' lanes).
bool walksBetter(const FoldRun& a, const FoldRun& b) {
    if (a.middleWalk.insideFraction != b.middleWalk.insideFraction) return a.middleWalk.insideFraction > b.middleWalk.insideFraction;
    return a.coverWalk.insideFraction > b.coverWalk.insideFraction;
}

// The largest angle change the smoothed net may give a spring pair: the folding's own limit, and at most the angle
// past which the figures count a pair as crumpled; -1 where the folding keeps its quads bilinear.
double pairLimitDegrees(const Project& project, const IsometricFoldOptions& options) {
    if (!mapsThroughSmoothNet(project.fold)) return -1.0;
    const double crumple = project.evaluation.crumpleAngleDegrees;
    return options.maxAngleChange > 0.0 ? std::min(crumple, options.maxAngleChange * 180.0 / M_PI) : crumple;
}

// One isometric solve and its M' (the walking figures are measureRun's).
// `smoothNetPairLimit`: the smooth net's guard (pairLimitDegrees); negative: the quads stay bilinear.
FoldRun isometricRun(const MassSpringSystem& system, const NavMesh& navmesh, const PhysicalSpace& space, const std::vector<double>& weights,
                     const IsometricFoldOptions& options, double smoothNetPairLimit, Context& context) {
    FoldRun run;
    const auto start = Clock::now();
    const IsometricFoldResult iso = foldIsometric(navmesh, space, weights, options, context);
    run.solverSeconds = secondsSince(start);
    // What the map reads is the net without kinks (smooth_folded_map.h), and so is every figure measured of it.
    const FoldedNetPoints net = smoothNetPairLimit < 0.0
                                    ? bilinearNet(navmesh, iso.vertices)
                                    : smoothFoldedNet(navmesh, iso.vertices, constraintsKept(system, navmesh, space, iso.vertices, smoothNetPairLimit));
    run.report = isometricReport(system, space, iso, net.midpoints);
    run.folded.vertices = net.vertices;
    classifyFoldedQuads(navmesh, run.folded);
    return run;
}

// The isometric folding from each start of startTurns, side by side on threads, measured; the one that walks best is
// returned with every start's turn and middle-walk figure. A run that cancels or fails stops the others.
FoldRun bestOfStarts(const MassSpringSystem& system, const NavMesh& navmesh, const std::vector<double>& sensitivity, const Project& project,
                     const WalkRoutes& routes, const std::vector<double>& weights, IsometricFoldOptions options, Context& context) {
    const std::vector<double> turns = startTurns(project.space);
    std::vector<FoldRun> runs(turns.size());
    std::vector<std::exception_ptr> errors(turns.size());
    std::vector<std::thread> threads;
    const auto solveOne = [&](size_t i, Context& c) {
        try {
            IsometricFoldOptions own = options;
            own.startTurn = turns[i];
            runs[i] = isometricRun(system, navmesh, project.space, weights, own, pairLimitDegrees(project, own), c);
            measureWalkingFigures(runs[i], navmesh, project, routes);  // what the choice reads; the rest for the kept one
        } catch (...) {
            errors[i] = std::current_exception();
            context.requestCancel();
        }
    };
    for (size_t i = 1; i < turns.size(); ++i)
        threads.emplace_back([&, i] {
            ChildContext child(context);
            solveOne(i, child);
        });
    solveOne(0, context);
    for (std::thread& t : threads) t.join();
    for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);
    size_t best = 0;
    for (size_t i = 1; i < runs.size(); ++i)
        if (runs[i].report.fitted && (!runs[best].report.fitted || walksBetter(runs[i], runs[best]))) best = i;
    std::vector<FoldRun::Start> starts;
    std::string line = "folded from " + std::to_string(runs.size()) + " starts, middle walk inside the thresholds:";
    for (size_t i = 0; i < runs.size(); ++i) {
        const FoldRun& run = runs[i];
        starts.push_back({turns[i], run.middleWalk.insideFraction, run.coverWalk.insideFraction, run.rigidView.crabMedian,
                          run.middleWalk.creasesPer100m});
        char part[64];
        std::snprintf(part, sizeof part, " %.1f deg %.1f%%%s", turns[i] * 180.0 / M_PI, 100.0 * run.middleWalk.insideFraction,
                      i == best ? " (kept)" : "");
        line += part;
    }
    context.info(line);
    FoldRun chosen = std::move(runs[best]);
    chosen.startTurn = turns[best];
    chosen.starts = std::move(starts);
    measureOtherFigures(chosen, system, navmesh, sensitivity, project, routes);
    return chosen;
}

// `warm`: an earlier run of this mesh whose positions (moved into project.space) the solve starts from.
FoldRun foldWithLevels(MassSpringSystem system, const std::vector<int>& levels, const NavMesh& navmesh,
                       const std::vector<double>& sensitivity, const Project& project, FoldMethod method,
                       const WalkRoutes& routes, Context& context, const FoldRun* warm = nullptr) {
    system.levels = levels;
    FoldRun run;
    const auto start = Clock::now();
    if (method == FoldMethod::MassSpring) {
        // From the earlier equilibrium before its projection into P (mass_spring.h says why), with the gain it had.
        const std::vector<glm::dvec2> none;
        const std::vector<glm::dvec2>& from = !warm ? none : warm->report.equilibriumPositions.empty() ? warm->report.positions
                                                                                                        : warm->report.equilibriumPositions;
        run.report = foldNavMesh(system, project.space, project.fold, context, from, warm ? warm->report.boundaryGain : 0.0);
        run.solverSeconds = secondsSince(start);
        run.folded = recoverFoldedMesh(navmesh, system, run.report.positions, &project.space);
    } else {
        const bool guided = std::any_of(levels.begin(), levels.end(), [](int l) { return l != 0; });
        const std::vector<double> weights = guided ? featureTriangleWeights(navmesh, levels, project.fold.sensitivityExponent) : std::vector<double>{};
        IsometricFoldOptions options;
        if (!routes.walkingDirection.empty()) {
            options.walkingWeight = project.fold.walkingWeight;
            options.walkingDirection = routes.walkingDirection;
        }
        // The pair limit, the pairs' bending and the crease term are part of the folding that keeps walking length (path
        // networks). On a whole floor folded isometrically its 40,000-odd pairs cost ten times a step's work and hold the
        // shrink from converging.
        const double bending = project.fold.bendingWeight, crease = project.fold.creaseWeight;
        if (project.fold.keepWalkingLength && (project.fold.maxPairAngleChangeDegrees > 0.0 || bending > 0.0 || crease > 0.0)) {
            options.maxAngleChange = project.fold.maxPairAngleChangeDegrees * M_PI / 180.0;
            options.anglePairs = anglePairsOf(system);
            for (const MassSpringSystem::SpringPair& pair : system.pairs)
                options.pairBendingFactor.push_back(std::pow(2.0, double(levels[size_t(pair.centre)]) * project.fold.sensitivityExponent));
            options.bendingWeight = bending;
            options.creaseWeight = crease;
            options.creaseAngle = project.fold.creaseAngleDegrees * M_PI / 180.0;
        }
        if (warm) {
            // The tune loop: from the start an earlier solve chose, moved with its result.
            options.start = warm->folded.vertices;
            run = isometricRun(system, navmesh, project.space, weights, options, pairLimitDegrees(project, options), context);
            run.startTurn = warm->startTurn;
        } else if (foldsFromSeveralStarts(project.fold) && !startsAsItIs(navmesh, project.space, options)) {
            run = bestOfStarts(system, navmesh, sensitivity, project, routes, weights, options, context);
            run.solverSeconds = secondsSince(start);
            return run;
        } else {
            run = isometricRun(system, navmesh, project.space, weights, options, pairLimitDegrees(project, options), context);
        }
    }
    measureRun(run, system, navmesh, sensitivity, project, routes);
    return run;
}

// The figures that read S_i (the high-sensitivity angle change): all a run kept by a refold needs again.
void measureSensitiveFigures(FoldRun& run, const MassSpringSystem& system, const std::vector<double>& sensitivity, const Project& project) {
    run.distortion = measurePathDistortion(system, run.report.pairAngleChange, run.report.springLengthRatio, sensitivity,
                                           project.evaluation, run.folded.flippedQuads.size(), run.folded.degenerateQuads.size());
}

// The walking figures of a run's M': the gain on both walks and the rigid view on the middle walk.
void measureWalkingFigures(FoldRun& run, const NavMesh& navmesh, const Project& project, const WalkRoutes& routes) {
    if (run.report.positions.size() != navmesh.interiorEdges().size()) return;
    const BezierMap map(navmesh.quadMesh(), run.folded.vertices, run.report.positions);
    run.middleWalk = measureWalkGain(map, routes.middle, project.evaluation);
    run.coverWalk = measureWalkGain(map, routes.cover, project.evaluation);
    // A frame every 10 cm: the turn is summed over metres, so the walk's own frame rate adds nothing.
    run.rigidView = rigidViewMotion(navmesh, map, walkPath(navmesh, map, routes.middle, 1.0, 10.0));
}

// The figures of a run's M' besides the walking ones the start choice reads (the steered visitor's among them).
void measureOtherFigures(FoldRun& run, const MassSpringSystem& system, const NavMesh& navmesh, const std::vector<double>& sensitivity,
                         const Project& project, const WalkRoutes& routes) {
    run.navmeshDistortion = navMeshDistortion(navmesh, run.folded.vertices);
    run.overlaps = measureFoldOverlaps(navmesh, run.folded.vertices, project.render.geodesicRadius);
    if (run.report.positions.size() == navmesh.interiorEdges().size())
        run.steeredWalk = steeredRigidViewWalk(navmesh, BezierMap(navmesh.quadMesh(), run.folded.vertices, run.report.positions),
                                               routes.middle, project.walk, project.evaluation);
    measureSensitiveFigures(run, system, sensitivity, project);
}

void measureRun(FoldRun& run, const MassSpringSystem& system, const NavMesh& navmesh, const std::vector<double>& sensitivity,
                const Project& project, const WalkRoutes& routes) {
    measureWalkingFigures(run, navmesh, project, routes);
    measureOtherFigures(run, system, navmesh, sensitivity, project, routes);
}

nlohmann::json point(glm::dvec2 p) { return nlohmann::json::array({p.x, p.y}); }

nlohmann::json startsJson(const FoldRun& run) {
    nlohmann::json starts = nlohmann::json::array();
    for (const FoldRun::Start& s : run.starts)
        starts.push_back({{"turn_deg", s.turn * 180.0 / M_PI}, {"middle_walk_gain_inside", s.middleWalkInside},
                          {"cover_walk_gain_inside", s.coverWalkInside}, {"rigid_view_crab_median_deg", s.crabMedianDegrees},
                          {"middle_walk_creases_per_100m", s.middleWalkCreasesPer100m}});
    return starts;
}

nlohmann::json summaryJson(const FoldRun& run) {
    const PathDistortion& d = run.distortion;
    return {{"fitted", run.report.fitted},
            {"problem", run.report.problem},
            {"stiffness", run.report.stiffness},
            {"iterations", run.report.iterations},
            {"solver_seconds", run.solverSeconds},
            {"angle_change_avg_deg", d.all.average},
            {"angle_change_max_deg", d.all.maximum},
            {"high_sensitivity_angle_change_avg_deg", d.highSensitivity.average},
            {"high_sensitivity_angle_change_max_deg", d.highSensitivity.maximum},
            {"translation_gain_mean", d.gainMean},
            {"translation_gain_min", d.gainMin},
            {"translation_gain_max", d.gainMax},
            {"translation_gain_inside_thresholds", d.gainInsideThresholds},
            {"crumpled_fraction", d.crumpledFraction},
            {"delta_n_avg", run.navmeshDistortion.average},
            {"delta_n_max", run.navmeshDistortion.maximum},
            {"delta_n_degenerate_triangles", run.navmeshDistortion.degenerate},
            {"flipped_quads", run.folded.flippedQuads},
            {"degenerate_quads", run.folded.degenerateQuads},
            {"overlapping_pairs", run.overlaps.overlappingPairs},
            {"safe_radius_m", std::isfinite(run.overlaps.safeRadius) ? nlohmann::json(run.overlaps.safeRadius) : nlohmann::json(nullptr)},
            {"near_overlaps", run.overlaps.nearOverlaps},
            {"middle_walk_gain_inside", run.middleWalk.insideFraction},
            {"middle_walk_gain_median", run.middleWalk.median},
            {"middle_walk_creases_per_100m", run.middleWalk.creasesPer100m},
            {"cover_walk_gain_inside", run.coverWalk.insideFraction},
            {"cover_walk_gain_median", run.coverWalk.median},
            {"rigid_view_crab_median_deg", run.rigidView.crabMedian},
            {"rigid_view_turn_median_deg_per_m", run.rigidView.turnMedian},
            {"rigid_view_turn_undetected_fraction", run.rigidView.turnUndetectedFraction},
            {"steered_walk_gain_inside", run.steeredWalk.insideFraction},
            {"steered_walk_gain_median", run.steeredWalk.gainMedian},
            {"steered_walk_off_route_p90_m", run.steeredWalk.offRouteP90},
            {"steered_walk_reached_end", run.steeredWalk.reachedEnd},
            {"start_turn_deg", run.startTurn * 180.0 / M_PI},
            {"starts", startsJson(run)}};
}

// A run kept as it is: its figures again, all of them when what they read besides S_i changed (`all`: the draw
// radius, the gain thresholds), else only those that read S_i.
void keptRunFigures(FoldRun& run, const MassSpringSystem& system, const NavMesh& navmesh, const std::vector<double>& sensitivity,
                    const Project& project, const WalkRoutes& routes, bool all) {
    if (all) measureRun(run, system, navmesh, sensitivity, project, routes);
    else measureSensitiveFigures(run, system, sensitivity, project);
}

// Solves the runs asked for (from `earlier`'s where given) and re-measures the others with result.sensitivity. The
// two solves are independent: the unguided one runs on a second thread (deterministic either way).
void foldBothRuns(FoldStageResult& result, const NavMesh& navmesh, const Project& project, const FoldStageResult* earlier,
                  bool guided, bool unguided, bool remeasureAll, Context& context) {
    const std::vector<int>& levels = result.system.levels;
    const FoldMethod method = result.method;
    std::exception_ptr otherError;
    std::thread other;
    if (unguided)
        other = std::thread([&] {
            try {
                ChildContext child(context);
                result.withoutGuidance = foldWithLevels(result.system, std::vector<int>(levels.size(), 0), navmesh, result.sensitivity,
                                                        project, method, result.routes, child, earlier ? &earlier->withoutGuidance : nullptr);
            } catch (...) {
                otherError = std::current_exception();
            }
        });
    else
        keptRunFigures(result.withoutGuidance, result.system, navmesh, result.sensitivity, project, result.routes, remeasureAll);
    try {
        if (guided)
            result.withGuidance = foldWithLevels(result.system, levels, navmesh, result.sensitivity, project, method, result.routes, context,
                                                 earlier ? &earlier->withGuidance : nullptr);
        else
            keptRunFigures(result.withGuidance, result.system, navmesh, result.sensitivity, project, result.routes, remeasureAll);
    } catch (...) {
        context.requestCancel();  // stop the other run early, then report this error
        if (other.joinable()) other.join();
        throw;
    }
    if (other.joinable()) other.join();
    if (otherError) std::rethrow_exception(otherError);
}

}  // namespace

FoldStageResult refoldStage(const Project& project, const NavMesh& navmesh, const FoldStageResult& earlier,
                            std::vector<double> sensitivity, bool guided, bool unguided, Context& context) {
    FoldStageResult result = earlier;
    result.sensitivity = std::move(sensitivity);
    result.system.levels = sensitivityLevels(result.sensitivity);
    FoldStageResult start = earlier;  // the earlier runs, moved into the new room
    for (FoldRun* run : {&start.withGuidance, &start.withoutGuidance}) {
        for (glm::dvec2& p : run->report.positions) p = moveIntoRoom(p, earlier.space, project.space);
        for (glm::dvec2& p : run->report.equilibriumPositions) p = moveIntoRoom(p, earlier.space, project.space);
        for (glm::dvec2& p : run->folded.vertices) p = moveIntoRoom(p, earlier.space, project.space);
    }
    result.space = project.space;
    // The walking directions follow the walking weight: found when it is switched on, dropped when off.
    if (result.method == FoldMethod::Isometric && project.fold.walkingWeight > 0.0) {
        if (result.routes.walkingDirection.empty()) result.routes.walkingDirection = walkingDirections(navmesh, skeletonWalk(navmesh));
    } else {
        result.routes.walkingDirection.clear();
    }
    // The kept runs' other figures read the draw radius and the evaluation's thresholds.
    const EvaluationParameters& was = earlier.measuredEvaluation;
    const bool remeasureAll = project.render.geodesicRadius != earlier.measuredRadius || project.evaluation.gainLow != was.gainLow ||
                              project.evaluation.gainHigh != was.gainHigh || project.evaluation.crumpleAngleDegrees != was.crumpleAngleDegrees;
    result.measuredRadius = project.render.geodesicRadius;
    result.measuredEvaluation = project.evaluation;
    foldBothRuns(result, navmesh, project, &start, guided, unguided, remeasureAll, context);
    return result;
}

glm::dvec2 moveIntoRoom(glm::dvec2 p, const PhysicalSpace& from, const PhysicalSpace& to) {
    const glm::dvec2 local = from.toLocal(p);
    return to.fromLocal({local.x * to.width / from.width, local.y * to.depth / from.depth});
}

std::vector<glm::dvec3> sensitivityEyes(const MassSpringSystem& system, const NavMesh& navmesh, const Project& project) {
    std::vector<glm::dvec3> eyes;
    const double y = navmesh.floorHeight() + project.bake.eyeHeight;
    for (const glm::dvec2& m : system.rest) eyes.emplace_back(m.x, y, m.y);
    return eyes;
}

FoldStageResult runFoldStage(const Project& project, const Scene& scene, const NavMesh& navmesh, const Atlas& atlas,
                             const FeatureMap& featureMap, bool featureGuidance, Context& context, FoldMethod method,
                             const std::vector<double>* knownSensitivity) {
    FoldStageResult result;
    result.featureGuidance = featureGuidance;
    result.method = method;
    result.space = project.space;
    result.measuredRadius = project.render.geodesicRadius;
    result.measuredEvaluation = project.evaluation;
    result.system = buildMassSpringSystem(navmesh);
    const std::vector<glm::dvec3> eyes = sensitivityEyes(result.system, navmesh, project);
    SensitivityOptions options;
    options.resolution = project.fold.sensitivityResolution;
    const auto start = Clock::now();
    if (knownSensitivity) {
        FOLDVR_CHECK(knownSensitivity->size() == eyes.size(), "one known S_i per mass");
        result.sensitivity = *knownSensitivity;
    } else {
        result.sensitivity = computeSensitivity(scene, atlas, featureMap.f, eyes, options, context);
    }
    result.sensitivitySeconds = secondsSince(start);
    result.system.levels = sensitivityLevels(result.sensitivity);
    result.routes = WalkRoutes{middleWalk(navmesh), coveringPath(navmesh), {}};
    if (method == FoldMethod::Isometric && project.fold.walkingWeight > 0.0)
        result.routes.walkingDirection = walkingDirections(navmesh, skeletonWalk(navmesh));
    foldBothRuns(result, navmesh, project, nullptr, true, true, true, context);
    return result;
}

void saveFoldResult(const std::string& folder, const NavMesh& navmesh, const FoldStageResult& result) {
    const FoldRun& run = result.chosen();
    RawPolygonMesh folded;
    for (const glm::dvec2& v : run.folded.vertices) folded.vertices.emplace_back(v.x, navmesh.floorHeight(), v.y);
    for (size_t f = 0; f < navmesh.faceCount(); ++f) {
        const auto q = navmesh.faceVertices(int(f));
        folded.faces.push_back({q[0], q[1], q[2], q[3]});
    }
    using nlohmann::json;
    json masses = json::array(), springs = json::array(), pairs = json::array(), vertices = json::array();
    for (const glm::dvec2& v : run.folded.vertices) vertices.push_back(point(v));
    const MassSpringSystem& s = result.system;
    for (size_t i = 0; i < s.massCount(); ++i)
        masses.push_back({{"rest", point(s.rest[i])}, {"position", point(run.report.positions[i])}, {"sensitivity", result.sensitivity[i]},
                          {"level", result.featureGuidance ? s.levels[i] : 0}, {"edge", {s.edges[i].v0, s.edges[i].v1}}});
    for (size_t i = 0; i < s.springs.size(); ++i)
        springs.push_back({{"masses", {s.springs[i][0], s.springs[i][1]}}, {"rest_length", s.restLength[i]},
                           {"length_ratio", run.report.springLengthRatio[i]}});
    for (size_t i = 0; i < s.pairs.size(); ++i)
        pairs.push_back({{"centre", s.pairs[i].centre}, {"a", s.pairs[i].a}, {"b", s.pairs[i].b},
                         {"angle_change_deg", run.report.pairAngleChange[i]}});
    const json doc = {{"format", "foldvr-fold"},
                      {"version", 1},
                      {"method", toString(result.method)},
                      {"feature_guidance", result.featureGuidance},
                      {"sensitivity_seconds", result.sensitivitySeconds},
                      {"with_feature_guidance", summaryJson(result.withGuidance)},
                      {"without_feature_guidance", summaryJson(result.withoutGuidance)},
                      {"vertices", vertices},
                      {"masses", masses},
                      {"springs", springs},
                      {"spring_pairs", pairs}};
    // fold.json alone holds the result (M' and the masses), written atomically: a fold killed at any point leaves
    // either the previous fold.json or the new one, whole. The OBJ beside it is an export for other tools.
    writeFileAtomically((std::filesystem::path(folder) / "fold.json").string(), doc.dump(1) + "\n");
    writeObj((std::filesystem::path(folder) / "folded_navmesh.obj").string(), folded);
}

Folding foldingOf(const FoldStageResult& result, bool guided) {
    const FoldRun& run = guided ? result.withGuidance : result.withoutGuidance;
    Folding f;
    f.method = result.method;
    f.featureGuidance = guided;
    f.fitted = run.report.fitted;
    f.stiffness = run.report.stiffness;
    f.vertices = run.folded.vertices;
    f.masses = run.report.positions;
    f.pairAngleChange = run.report.pairAngleChange;
    f.springLengthRatio = run.report.springLengthRatio;
    f.flippedQuads = run.folded.flippedQuads.size();
    f.degenerateQuads = run.folded.degenerateQuads.size();
    f.solverSeconds = run.solverSeconds;
    return f;
}

std::string formatFoldSummary(const FoldStageResult& r) {
    const PathDistortion& w = r.withGuidance.distortion;
    const PathDistortion& o = r.withoutGuidance.distortion;
    char buffer[2048];
    std::snprintf(buffer, sizeof buffer,
                  "folding method: %s\n"
                  "path distortion (angle change of spring pairs, degrees)   %10s %10s %8s\n"
                  "  whole path, average                                    %10.2f %10.2f %7.1f%%\n"
                  "  whole path, maximum                                    %10.2f %10.2f %7.1f%%\n"
                  "  top-50%% sensitivity, average                           %10.2f %10.2f %7.1f%%\n"
                  "  top-50%% sensitivity, maximum                           %10.2f %10.2f %7.1f%%\n"
                  "walking distortion\n"
                  "  translation gain mean [min, max]          %6.3f [%5.3f, %5.3f]   %6.3f [%5.3f, %5.3f]\n"
                  "  springs with gain in detection thresholds  %10.1f%%   %10.1f%%\n"
                  "  crumpled spring pairs                      %10.1f%%   %10.1f%%\n"
                  "  flipped / degenerate quads of M'           %6zu / %-6zu  %6zu / %-6zu\n"
                  "navigation-mesh distortion delta_n (Sorkine), average / maximum\n"
                  "                                             %7.2f / %-9.2f %7.2f / %-9.2f\n",
                  r.method == FoldMethod::MassSpring ? "mass-spring (Alg. 2)" : "isometric (SAM-style re-implementation)",
                  "with FG", "without FG", "red.", w.all.average, o.all.average, reductionPercent(o.all.average, w.all.average),
                  w.all.maximum, o.all.maximum, reductionPercent(o.all.maximum, w.all.maximum), w.highSensitivity.average,
                  o.highSensitivity.average, reductionPercent(o.highSensitivity.average, w.highSensitivity.average),
                  w.highSensitivity.maximum, o.highSensitivity.maximum, reductionPercent(o.highSensitivity.maximum, w.highSensitivity.maximum),
                  w.gainMean, w.gainMin, w.gainMax, o.gainMean, o.gainMin, o.gainMax, 100.0 * w.gainInsideThresholds,
                  100.0 * o.gainInsideThresholds, 100.0 * w.crumpledFraction, 100.0 * o.crumpledFraction, w.flippedQuads,
                  w.degenerateQuads, o.flippedQuads, o.degenerateQuads, r.withGuidance.navmeshDistortion.average,
                  r.withGuidance.navmeshDistortion.maximum, r.withoutGuidance.navmeshDistortion.average,
                  r.withoutGuidance.navmeshDistortion.maximum);
    std::string text = buffer;
    const auto radius = [](const FoldOverlaps& o) {
        char b[32];
        if (std::isfinite(o.safeRadius)) std::snprintf(b, sizeof b, "%.2f m", o.safeRadius);
        else std::snprintf(b, sizeof b, "none");
        return std::string(b);
    };
    std::snprintf(buffer, sizeof buffer,
                  "overlaps of M' in P (pairs of quads; R* = the draw radius below which none is drawn together)\n"
                  "  overlapping pairs / R* / near the draw radius  %zu / %s / %zu      %zu / %s / %zu\n",
                  r.withGuidance.overlaps.overlappingPairs, radius(r.withGuidance.overlaps).c_str(), r.withGuidance.overlaps.nearOverlaps,
                  r.withoutGuidance.overlaps.overlappingPairs, radius(r.withoutGuidance.overlaps).c_str(),
                  r.withoutGuidance.overlaps.nearOverlaps);
    text += buffer;
    std::snprintf(buffer, sizeof buffer,
                  "gain per walked metre, inside the detection thresholds / median (middle walk along M's skeleton)\n"
                  "  middle walk (%5.1f m)                   %6.1f%% / %5.3f        %6.1f%% / %5.3f\n"
                  "  covering walk (%5.1f m)                 %6.1f%% / %5.3f        %6.1f%% / %5.3f\n",
                  r.withGuidance.middleWalk.virtualLength,
                  100 * r.withGuidance.middleWalk.insideFraction, r.withGuidance.middleWalk.median,
                  100 * r.withoutGuidance.middleWalk.insideFraction, r.withoutGuidance.middleWalk.median,
                  r.withGuidance.coverWalk.virtualLength, 100 * r.withGuidance.coverWalk.insideFraction,
                  r.withGuidance.coverWalk.median, 100 * r.withoutGuidance.coverWalk.insideFraction, r.withoutGuidance.coverWalk.median);
    text += buffer;
    std::snprintf(buffer, sizeof buffer,
                  "  creases on the middle walk (per 100 m)    %6.1f                 %6.1f   (turns of over %.0f deg within 10 cm: a visitor slides sideways)\n",
                  r.withGuidance.middleWalk.creasesPer100m, r.withoutGuidance.middleWalk.creasesPer100m, kCreaseDegrees);
    text += buffer;
    std::snprintf(buffer, sizeof buffer,
                  "the rigid view on the middle walk: crab median / view turn median (deg/m), share within %.1f deg/m\n"
                  "                                           %5.1f / %5.1f, %3.0f%%      %5.1f / %5.1f, %3.0f%%\n",
                  kUndetectedViewTurnDegreesPerMetre, r.withGuidance.rigidView.crabMedian, r.withGuidance.rigidView.turnMedian,
                  100 * r.withGuidance.rigidView.turnUndetectedFraction, r.withoutGuidance.rigidView.crabMedian,
                  r.withoutGuidance.rigidView.turnMedian, 100 * r.withoutGuidance.rigidView.turnUndetectedFraction);
    text += buffer;
    std::snprintf(buffer, sizeof buffer,
                  "a visitor steering along the middle walk (walk --steer): room metres with a gain inside / median, off the route p90\n"
                  "                                        %6.1f%% / %5.3f, %4.2f m%s   %6.1f%% / %5.3f, %4.2f m%s\n",
                  100 * r.withGuidance.steeredWalk.insideFraction, r.withGuidance.steeredWalk.gainMedian, r.withGuidance.steeredWalk.offRouteP90,
                  r.withGuidance.steeredWalk.reachedEnd ? "" : " (end not reached)", 100 * r.withoutGuidance.steeredWalk.insideFraction,
                  r.withoutGuidance.steeredWalk.gainMedian, r.withoutGuidance.steeredWalk.offRouteP90,
                  r.withoutGuidance.steeredWalk.reachedEnd ? "" : " (end not reached)");
    text += buffer;
    for (const auto& [label, run] : {std::pair{"with FG", &r.withGuidance}, std::pair{"without FG", &r.withoutGuidance}}) {
        if (run->starts.empty()) continue;
        text += std::string("starts (M turned by: middle walk inside the thresholds, its creases per 100 m, rigid view's crab median), ") +
                label + ":";
        for (const FoldRun::Start& s : run->starts) {
            std::snprintf(buffer, sizeof buffer, "  %.1f deg %.1f%% (%.1f creases, crab %.1f deg)%s", s.turn * 180.0 / M_PI,
                          100.0 * s.middleWalkInside, s.middleWalkCreasesPer100m, s.crabMedianDegrees, s.turn == run->startTurn ? " kept" : "");
            text += buffer;
        }
        text += "\n";
    }
    return text;
}

}  // namespace foldvr
