#include "solve/solver.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include "solve/transition.hpp"

namespace mdptrack::solve {
namespace {

using Clock = std::chrono::steady_clock;

int32_t ResolveThreads(int32_t requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int32_t>(std::min(hw, 64U));
}

// Runs fn(begin, end, worker) over [0, count) split into `threads` contiguous chunks.
template <typename Fn>
void ParallelFor(size_t count, int32_t threads, Fn&& fn) {
  const auto workers = static_cast<size_t>(std::max(1, threads));
  if (workers == 1 || count < 2) {
    fn(size_t{0}, count, size_t{0});
    return;
  }
  std::vector<std::thread> pool;
  const size_t chunk = (count + workers - 1) / workers;
  for (size_t w = 1; w < workers; ++w) {
    const size_t begin = std::min(count, w * chunk);
    const size_t end = std::min(count, begin + chunk);
    pool.emplace_back([&fn, begin, end, w] { fn(begin, end, w); });
  }
  fn(size_t{0}, std::min(count, chunk), size_t{0});
  for (std::thread& t : pool) t.join();
}

// Preference order of the tie rule: 0, +1, -1, +2, -2, ...
int32_t PreferredAction(int32_t rank) { return (rank % 2 == 1) ? (rank + 1) / 2 : -(rank / 2); }

// One target speed's arrays and sweeps. Layouts:
//   value_, policy_: model::StateIndex order, [k][iy][ix];
//   mix_: W_j, the heading-mixed values, [j][iy + pad][ix + pad] with replicated padding.
class SpeedSolver {
 public:
  SpeedSolver(const model::ModelParams& params, int32_t target_speed_mm_s, int32_t threads)
      : transition_(params, target_speed_mm_s),
        nx_(params.grid_vertices_x),
        ny_(params.grid_vertices_y),
        m_(params.heading_count),
        half_actions_(model::MaxActionSteps(params)),
        pad_(transition_.reach_cells()),
        stride_(static_cast<size_t>(nx_ + 2 * pad_)),
        plane_(stride_ * static_cast<size_t>(ny_ + 2 * pad_)),
        threads_(threads),
        value_(model::StatesPerSpeed(params), 0.0),
        policy_(model::StatesPerSpeed(params), 0),
        mix_(plane_ * static_cast<size_t>(m_), 0.0),
        reward_(static_cast<size_t>(nx_) * static_cast<size_t>(ny_)) {
    for (int32_t iy = 0; iy < ny_; ++iy) {
      for (int32_t ix = 0; ix < nx_; ++ix) {
        reward_[static_cast<size_t>(iy * nx_ + ix)] = transition_.Reward(ix, iy);
      }
    }
    offsets_.resize(static_cast<size_t>(m_));
    weights_.resize(static_cast<size_t>(m_));
    for (int32_t j = 0; j < m_; ++j) {
      const PositionStencil& s = transition_.stencil(j);
      for (size_t p = 0; p < kMaxStencilPoints; ++p) {
        offsets_[static_cast<size_t>(j)][p] =
            static_cast<ptrdiff_t>(s.points[p].dy_cells) * static_cast<ptrdiff_t>(stride_) +
            s.points[p].dx_cells;
        weights_[static_cast<size_t>(j)][p] = s.points[p].weight;
      }
      counts_.push_back(s.point_count);
    }
    // Computed rows: y > 0 for all headings, and y = 0 for headings 0..m/2.
    const int32_t cy = (ny_ - 1) / 2;
    for (int32_t k = 0; k < m_; ++k) {
      if (k <= m_ / 2) rows_.push_back({k, cy});
      for (int32_t iy = cy + 1; iy < ny_; ++iy) rows_.push_back({k, iy});
    }
    double max_abs_reward = 0.0;
    for (const double r : reward_) max_abs_reward = std::max(max_abs_reward, std::abs(r));
    value_scale_ = max_abs_reward / (1.0 - transition_.discount());
  }

  SpeedSolution Solve(const SolveOptions& options, bool* converged_out) {
    const auto start = Clock::now();
    const double eval_tol = options.evaluation_tolerance_rel * value_scale_;
    const double tie_tol = options.tie_tolerance_rel * value_scale_;
    SpeedSolution out;
    out.target_speed_mm_s = transition_.target_speed_mm_s();
    bool evaluated = false;
    bool done = false;
    ComputeMix();
    while (out.improvement_steps < options.max_improvement_steps) {
      double residual = 0.0;
      const size_t changes = Improve(tie_tol, &residual);
      ++out.improvement_steps;
      if (changes == 0 && evaluated) {
        out.bellman_residual = residual;
        done = true;
        break;
      }
      evaluated = false;
      // Change of the last sweep, V_new - V_old: its span bounds the error of V up to a
      // constant, and the constant does not affect any greedy choice (it shifts every Q of
      // a state equally), so the span decides convergence and the constant is extrapolated.
      DeltaRange delta{};
      for (int32_t sweep = 0; sweep < options.max_sweeps_per_evaluation; ++sweep) {
        delta = Sweep();
        ++out.evaluation_sweeps;
        if (delta.max - delta.min <= eval_tol) {
          evaluated = true;
          break;
        }
        ComputeMix();
      }
      // MacQueen bounds: V_pi lies in V + gamma/(1-gamma) [min delta, max delta]; take the
      // middle. The shift is one constant for every state, so V stays exactly symmetric.
      if (delta.min <= delta.max) {
        const double gamma = transition_.discount();
        const double shift = gamma / (1.0 - gamma) * 0.5 * (delta.min + delta.max);
        for (double& v : value_) v += shift;
      }
      ComputeMix();
    }
    *converged_out = done;
    out.action = policy_;
    out.value = value_;
    out.solve_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return out;
  }

 private:
  struct Row {
    int32_t heading;
    int32_t iy;
  };
  struct DeltaRange {
    double min = std::numeric_limits<double>::infinity();
    double max = -std::numeric_limits<double>::infinity();
  };

  size_t RowOffset(int32_t heading, int32_t iy) const {
    return (static_cast<size_t>(heading) * static_cast<size_t>(ny_) + static_cast<size_t>(iy)) *
           static_cast<size_t>(nx_);
  }
  int32_t Wrap(int32_t j) const { return j < 0 ? j + m_ : (j >= m_ ? j - m_ : j); }
  // The mirror row of (heading, iy), or false for the self-mirror rows.
  bool MirrorRow(const Row& row, Row* mirror) const {
    const int32_t cy = (ny_ - 1) / 2;
    if (row.iy == cy && (row.heading == 0 || row.heading == m_ / 2)) return false;
    *mirror = {(m_ - row.heading) % m_, ny_ - 1 - row.iy};
    return true;
  }

  // W_j = p V_j + (1-p)/2 (V_{j-1} + V_{j+1}) on the grid, then the edge replicated.
  void ComputeMix() {
    const double keep = transition_.heading_keep();
    const double side = transition_.heading_side();
    const auto pad = static_cast<size_t>(pad_);
    const auto nx = static_cast<size_t>(nx_);
    // Planes 0..m/2 are computed; plane m-j is plane j with its (padded) rows reversed:
    // W_{m-j}(x, -y) = p V_{m-j}(x, -y) + (1-p)/2 (V_{m-j-1} + V_{m-j+1})(x, -y) equals
    // W_j(x, y) to the bit, since V is exactly symmetric and a + b == b + a.
    const size_t computed = static_cast<size_t>(m_ / 2) + 1;
    ParallelFor(computed, threads_, [&](size_t begin, size_t end, size_t) {
      for (size_t j = begin; j < end; ++j) {
        const auto jj = static_cast<int32_t>(j);
        double* plane = mix_.data() + j * plane_;
        for (int32_t iy = 0; iy < ny_; ++iy) {
          const double* vk = value_.data() + RowOffset(jj, iy);
          const double* vm = value_.data() + RowOffset(Wrap(jj - 1), iy);
          const double* vp = value_.data() + RowOffset(Wrap(jj + 1), iy);
          double* dst = plane + (static_cast<size_t>(iy) + pad) * stride_ + pad;
          for (size_t ix = 0; ix < nx; ++ix)
            dst[ix] = HeadingMix(keep, side, vk[ix], vm[ix], vp[ix]);
          for (size_t i = 1; i <= pad; ++i) {
            *(dst - i) = dst[0];
            dst[nx - 1 + i] = dst[nx - 1];
          }
        }
        for (size_t iy = 0; iy < pad; ++iy) {
          std::memcpy(plane + iy * stride_, plane + pad * stride_, stride_ * sizeof(double));
          std::memcpy(plane + (pad + static_cast<size_t>(ny_) + iy) * stride_,
                      plane + (pad + static_cast<size_t>(ny_) - 1) * stride_,
                      stride_ * sizeof(double));
        }
      }
    });
    const size_t rows = plane_ / stride_;
    ParallelFor(static_cast<size_t>(m_) - computed, threads_,
                [&](size_t begin, size_t end, size_t) {
                  for (size_t i = begin; i < end; ++i) {
                    const size_t j = computed + i;
                    const double* src = mix_.data() + (static_cast<size_t>(m_) - j) * plane_;
                    double* dst = mix_.data() + j * plane_;
                    for (size_t r = 0; r < rows; ++r) {
                      std::memcpy(dst + r * stride_, src + (rows - 1 - r) * stride_,
                                  stride_ * sizeof(double));
                    }
                  }
                });
  }

  // One Jacobi sweep of V <- r + gamma T_pi W over the computed rows, then the mirror copy.
  // Returns the range of V_new - V_old.
  DeltaRange Sweep() {
    const double gamma = transition_.discount();
    const auto pad = static_cast<size_t>(pad_);
    std::vector<DeltaRange> deltas(static_cast<size_t>(std::max(1, threads_)));
    ParallelFor(rows_.size(), threads_, [&](size_t begin, size_t end, size_t worker) {
      DeltaRange delta{};
      for (size_t r = begin; r < end; ++r) {
        const Row row = rows_[r];
        double* v = value_.data() + RowOffset(row.heading, row.iy);
        const int8_t* pol = policy_.data() + RowOffset(row.heading, row.iy);
        const double* rew = reward_.data() + static_cast<size_t>(row.iy * nx_);
        const size_t row_base = (static_cast<size_t>(row.iy) + pad) * stride_ + pad;
        for (size_t ix = 0; ix < static_cast<size_t>(nx_); ++ix) {
          const auto j = static_cast<size_t>(Wrap(row.heading + pol[ix]));
          const double* w = mix_.data() + j * plane_ + row_base + ix;
          const std::array<ptrdiff_t, kMaxStencilPoints>& off = offsets_[j];
          const std::array<double, kMaxStencilPoints>& wt = weights_[j];
          // Same order as QValues(); a 4-point stencil's unused points would add +0.0.
          double acc = wt[0] * w[off[0]];
          acc += wt[1] * w[off[1]];
          acc += wt[2] * w[off[2]];
          acc += wt[3] * w[off[3]];
          if (counts_[j] > 4) {
            acc += wt[4] * w[off[4]];
            acc += wt[5] * w[off[5]];
          }
          const double updated = rew[ix] + gamma * acc;
          delta.min = std::min(delta.min, updated - v[ix]);
          delta.max = std::max(delta.max, updated - v[ix]);
          v[ix] = updated;
        }
      }
      deltas[worker] = delta;
    });
    for (const Row& row : rows_) {
      Row mirror{};
      if (!MirrorRow(row, &mirror)) continue;
      std::memcpy(value_.data() + RowOffset(mirror.heading, mirror.iy),
                  value_.data() + RowOffset(row.heading, row.iy),
                  static_cast<size_t>(nx_) * sizeof(double));
    }
    DeltaRange all{};
    for (const DeltaRange& d : deltas) {
      all.min = std::min(all.min, d.min);
      all.max = std::max(all.max, d.max);
    }
    return all;
  }

  // Greedy improvement with the tie rule of solver.hpp over the computed rows, then the
  // mirror copy (negated actions). Returns the number of changed actions; *residual gets
  // max |max_a Q - V|.
  size_t Improve(double tie_tol, double* residual) {
    const double gamma = transition_.discount();
    const auto pad = static_cast<size_t>(pad_);
    const auto nx = static_cast<size_t>(nx_);
    const auto action_count = static_cast<size_t>(2 * half_actions_ + 1);
    const auto workers = static_cast<size_t>(std::max(1, threads_));
    std::vector<size_t> changes(workers, 0);
    std::vector<double> residuals(workers, 0.0);
    ParallelFor(rows_.size(), threads_, [&](size_t begin, size_t end, size_t worker) {
      std::vector<double> q(action_count * nx);
      size_t changed = 0;
      double worst = 0.0;
      for (size_t r = begin; r < end; ++r) {
        const Row row = rows_[r];
        const double* rew = reward_.data() + static_cast<size_t>(row.iy * nx_);
        const size_t row_base = (static_cast<size_t>(row.iy) + pad) * stride_ + pad;
        for (size_t slot = 0; slot < action_count; ++slot) {
          const auto j =
              static_cast<size_t>(Wrap(row.heading + static_cast<int32_t>(slot) - half_actions_));
          const double* w = mix_.data() + j * plane_ + row_base;
          double* qa = q.data() + slot * nx;
          if (transition_.stencil(static_cast<int32_t>(j)).point_count == 4) {
            RowQ<4>(w, offsets_[j], weights_[j], rew, gamma, qa);
          } else {
            RowQ<kMaxStencilPoints>(w, offsets_[j], weights_[j], rew, gamma, qa);
          }
        }
        int8_t* pol = policy_.data() + RowOffset(row.heading, row.iy);
        const double* v = value_.data() + RowOffset(row.heading, row.iy);
        for (size_t ix = 0; ix < nx; ++ix) {
          double best = q[ix];
          for (size_t slot = 1; slot < action_count; ++slot)
            best = std::max(best, q[slot * nx + ix]);
          worst = std::max(worst, std::abs(best - v[ix]));
          const double floor_q = best - tie_tol;
          const int32_t current = pol[ix];
          if (q[static_cast<size_t>(current + half_actions_) * nx + ix] >= floor_q) continue;
          for (int32_t rank = 0; rank < static_cast<int32_t>(action_count); ++rank) {
            const int32_t a = PreferredAction(rank);
            if (q[static_cast<size_t>(a + half_actions_) * nx + ix] >= floor_q) {
              pol[ix] = static_cast<int8_t>(a);
              ++changed;
              break;
            }
          }
        }
      }
      changes[worker] = changed;
      residuals[worker] = worst;
    });
    for (const Row& row : rows_) {
      Row mirror{};
      if (!MirrorRow(row, &mirror)) continue;
      const int8_t* src = policy_.data() + RowOffset(row.heading, row.iy);
      int8_t* dst = policy_.data() + RowOffset(mirror.heading, mirror.iy);
      for (size_t ix = 0; ix < nx; ++ix) dst[ix] = static_cast<int8_t>(-src[ix]);
    }
    *residual = *std::max_element(residuals.begin(), residuals.end());
    size_t total = 0;
    for (const size_t c : changes) total += c;
    return total;
  }

  // Q over one row for one next heading: the vectorizable stencil. Summation order equals
  // QValues() (the omitted points of a 4-point stencil add +0.0, which changes nothing).
  template <size_t kPoints>
  void RowQ(const double* w, const std::array<ptrdiff_t, kMaxStencilPoints>& off,
            const std::array<double, kMaxStencilPoints>& wt, const double* rew, double gamma,
            double* q) const {
    for (size_t ix = 0; ix < static_cast<size_t>(nx_); ++ix) {
      double acc = 0.0;
      for (size_t p = 0; p < kPoints; ++p) acc += wt[p] * w[static_cast<ptrdiff_t>(ix) + off[p]];
      q[ix] = rew[ix] + gamma * acc;
    }
  }

  Transition transition_;
  int32_t nx_;
  int32_t ny_;
  int32_t m_;
  int32_t half_actions_;
  int32_t pad_;
  size_t stride_;
  size_t plane_;
  int32_t threads_;
  double value_scale_ = 1.0;
  std::vector<double> value_;
  std::vector<int8_t> policy_;
  std::vector<double> mix_;
  std::vector<double> reward_;
  std::vector<std::array<ptrdiff_t, kMaxStencilPoints>> offsets_;
  std::vector<std::array<double, kMaxStencilPoints>> weights_;
  std::vector<int32_t> counts_;  // Used points per stencil (4 or 6).
  std::vector<Row> rows_;
};

bool CheckParams(const model::ModelParams& params, std::string* error) {
  const model::ModelStatus status = model::Validate(params);
  if (status == model::ModelStatus::kOk) return true;
  if (error != nullptr) {
    *error =
        "model parameters invalid (ModelStatus " + std::to_string(static_cast<int>(status)) + ")";
  }
  return false;
}

}  // namespace

std::optional<SpeedSolution> SolveSpeed(const model::ModelParams& params, int32_t target_speed_mm_s,
                                        const SolveOptions& options, std::string* error) {
  if (!CheckParams(params, error)) return std::nullopt;
  if (options.max_sweeps_per_evaluation < 1 || options.max_improvement_steps < 1 ||
      !(options.evaluation_tolerance_rel >= 0.0) || !(options.tie_tolerance_rel >= 0.0) ||
      !std::isfinite(options.evaluation_tolerance_rel) ||
      !std::isfinite(options.tie_tolerance_rel)) {
    if (error != nullptr) *error = "solve options out of range";
    return std::nullopt;
  }
  if (target_speed_mm_s < 0 || target_speed_mm_s > 100000) {
    if (error != nullptr) *error = "target speed out of range [0, 100000] mm/s";
    return std::nullopt;
  }
  SpeedSolver solver(params, target_speed_mm_s, ResolveThreads(options.threads));
  bool converged = false;
  SpeedSolution solution = solver.Solve(options, &converged);
  if (!converged) {
    if (error != nullptr) {
      *error = "speed " + std::to_string(target_speed_mm_s) + " mm/s: no convergence in " +
               std::to_string(options.max_improvement_steps) + " improvement steps";
    }
    return std::nullopt;
  }
  return solution;
}

uint64_t EstimateSolveMemoryBytes(const model::ModelParams& params, int32_t threads) {
  // The process itself (binary, stacks, allocator slack): `mdptrack solve` refusing a model
  // peaks at 5 MiB resident; 16 MiB leaves room.
  constexpr uint64_t kProcessBytes = uint64_t{16} << 20;
  const auto count = static_cast<uint64_t>(params.target_speed_count);
  const uint64_t n = model::StatesPerSpeed(params);
  const auto m = static_cast<uint64_t>(params.heading_count);
  int32_t reach_cells = 0;
  for (int32_t i = 0; i < params.target_speed_count; ++i) {
    reach_cells =
        std::max(reach_cells, Transition(params, params.target_speed_mm_s[i]).reach_cells());
  }
  const auto pad = static_cast<uint64_t>(reach_cells);
  const uint64_t plane = (static_cast<uint64_t>(params.grid_vertices_x) + 2 * pad) *
                         (static_cast<uint64_t>(params.grid_vertices_y) + 2 * pad);
  const uint64_t grid =
      static_cast<uint64_t>(params.grid_vertices_x) * static_cast<uint64_t>(params.grid_vertices_y);
  // SpeedSolver: value_ (double) and policy_ (int8) per state, mix_ (double) per padded plane
  // and heading, reward_ (double) per vertex; its result copies actions and values again.
  const uint64_t per_solver =
      n * (sizeof(double) + 1) * 2 + plane * m * sizeof(double) + grid * sizeof(double);
  const uint64_t concurrent =
      std::min<uint64_t>(count, static_cast<uint64_t>(ResolveThreads(threads)));
  // Solved speeds (actions and values) and the file's bytes (the same again, plus headers).
  const uint64_t per_result = n * (sizeof(double) + 1);
  return kProcessBytes + concurrent * per_solver + 2 * count * per_result;
}

std::optional<PolicySet> SolveAll(const model::ModelParams& params, const SolveOptions& options,
                                  std::string* error) {
  if (!CheckParams(params, error)) return std::nullopt;
  const int32_t count = params.target_speed_count;
  const int32_t threads = std::min(ResolveThreads(options.threads), count);
  std::vector<std::optional<SpeedSolution>> results(static_cast<size_t>(count));
  std::vector<std::string> errors(static_cast<size_t>(count));
  std::atomic<int32_t> next{0};
  std::mutex progress_mutex;
  int32_t done = 0;
  SolveOptions per_speed = options;
  per_speed.threads = 1;
  auto worker = [&] {
    for (int32_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) {
      const auto slot = static_cast<size_t>(i);
      results[slot] = SolveSpeed(params, params.target_speed_mm_s[i], per_speed, &errors[slot]);
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (options.progress) options.progress(done, count);
    }
  };
  std::vector<std::thread> pool;
  for (int32_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  PolicySet set;
  set.params = params;
  set.model_hash = model::ModelHash(params);
  for (size_t i = 0; i < results.size(); ++i) {
    if (!results[i]) {
      if (error != nullptr) *error = errors[i];
      return std::nullopt;
    }
    set.speeds.push_back(std::move(*results[i]));
  }
  return set;
}

double BellmanResidual(const model::ModelParams& params, int32_t target_speed_mm_s,
                       const std::vector<double>& value) {
  const Transition transition(params, target_speed_mm_s);
  std::vector<double> q(static_cast<size_t>(params.action_count));
  double worst = 0.0;
  for (int32_t k = 0; k < params.heading_count; ++k) {
    for (int32_t iy = 0; iy < params.grid_vertices_y; ++iy) {
      for (int32_t ix = 0; ix < params.grid_vertices_x; ++ix) {
        QValues(transition, value, ix, iy, k, q);
        const double best = *std::max_element(q.begin(), q.end());
        worst = std::max(worst, std::abs(best - value[model::StateIndex(params, ix, iy, k)]));
      }
    }
  }
  return worst;
}

}  // namespace mdptrack::solve
