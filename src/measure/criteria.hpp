// The figures behind `orientlab compare`: the lecture's criteria (slide "Criteria for Orientation
// Formats") measured for the four representations on the spot. No figure is typed in: operation
// counts come from running orient's templated code on orient::Counted (orient/costs.hpp), times from a timing loop on
// this machine, interpolation and integration figures from running those algorithms.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "orient/op_count.hpp"

namespace measure {

struct OpFigures {
  orient::OpCounts counted;  // multiplications, additions, divisions, elementary functions
  double ns = 0;             // measured time per operation, best of several rounds
  std::string route;         // how the representation does it ("Hamilton product q2 q1", ...)
};

struct InterpolationFigures {
  std::string method;                        // "matrix-lerp", "euler-lerp (ZYX)", "rotvec lerp", "slerp"
  std::optional<double> speed_deviation;     // max |speed/mean − 1|; none if the path is no rotation
  std::optional<double> path_excess;         // path length / great-arc angle − 1
  std::optional<double> det_at_half;         // matrix-lerp: det((M_A + M_B)/2)
  std::optional<double> orthonormality_at_half;  // matrix-lerp: ‖MᵀM − I‖_F at t = ½
  std::optional<double> nlerp_speed_deviation;   // quaternion only: NLERP beside SLERP
  std::optional<double> nlerp_path_excess;
  std::optional<double> lerp_norm_at_half;       // quaternion only: ‖(q_A + q_B)/2‖ of the raw lerp
};

struct IntegrationFigures {
  std::optional<double> angle_error;              // radians from the exact exp map after the spin
  std::optional<double> drift;                    // | ‖q‖ − 1 |, ‖RᵀR − I‖_F, 0 for Euler
  std::optional<double> angle_error_renormalized; // the same with renormalization every step
  std::string note;                               // why there is no figure, if there is none
};

struct RepresentationFigures {
  std::string key;    // "matrix", "euler-ZYX", "axis-angle", "quat" (the calculator's REP names)
  std::string title;  // "Matrix", "Euler ZYX", ...
  int numbers = 0;    // numbers stored
  int degrees_of_freedom = 3;
  OpFigures compose, rotate;
  orient::OpCounts to_matrix;             // converting to a rotation matrix (zero for the matrix)
  std::optional<OpFigures> rotate_naive;  // quaternion: q v q⁻¹ as two Hamilton products
  InterpolationFigures interpolation;
  IntegrationFigures integration;
};

// The fixed scenarios every figure is measured on, reported beside the figures.
struct ComparisonSetup {
  std::vector<double> interpolate_from;  // quaternions (w x y z): 30° about x
  std::vector<double> interpolate_to;    // 150° about (0, 1, 1)/√2
  double interpolate_angle = 0;          // radians between them
  int speed_samples = 101;
  std::vector<double> omega{0.2, 0.3, 1.0};  // rad/s, world frame
  double dt = 0.01;
  int steps = 1000;
  double timing_seconds = 0;  // how long the timing loops ran in total
  int timing_batch = 0;       // operations per timed batch
};

struct Comparison {
  ComparisonSetup setup;
  std::vector<RepresentationFigures> reps;  // matrix, Euler, axis-angle, quaternion
};

// Measures everything; `time_budget_s` is the total spent in timing loops (~0.2 s by default).
Comparison measure_comparison(double time_budget_s = 0.2);

}  // namespace measure
