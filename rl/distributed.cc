#include "rl/distributed.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace hmloco::rl {
namespace {

void BroadcastNormalizer(Communicator& comm, ObservationNormalizer* normalizer) {
  if (!normalizer) return;
  Eigen::VectorXd mean = normalizer->mean(), var = normalizer->var();
  double count = normalizer->count();
  comm.Broadcast(mean.data(), static_cast<int>(mean.size()));
  comm.Broadcast(var.data(), static_cast<int>(var.size()));
  comm.Broadcast(&count, 1);
  normalizer->SetState(mean, var, count);
}

}  // namespace

void BroadcastParameters(Communicator& comm, ActorCritic* ac) {
  if (!comm.distributed()) return;
  BroadcastParameterValues(comm, ac->Parameters());
  BroadcastNormalizer(comm, ac->actor_normalizer());
  BroadcastNormalizer(comm, ac->critic_normalizer());
}

void ReduceMoments(Communicator& comm, BatchMoments* m) {
  Eigen::VectorXd scratch;
  ReduceMoments(comm, m, &scratch);
}

void ReduceMoments(Communicator& comm, BatchMoments* m, Eigen::VectorXd* sums) {
  if (!comm.distributed()) return;
  const Eigen::Index dim = m->mean.size();
  // [n, n * mean] summed: the job's count and mean (resizing to the same size does not allocate).
  sums->resize(dim + 1);
  (*sums)[0] = m->count;
  sums->tail(dim) = m->mean * m->count;
  comm.Sum(sums->data(), static_cast<int>(sums->size()));
  const double total = (*sums)[0];
  if (total == 0.0) {
    m->count = 0.0;
    return;
  }
  sums->tail(dim) /= total;  // the job's mean
  // M2 about the job's mean: M2_r + n_r (mean_r - mean)^2, summed.
  m->m2.array() += m->count * (m->mean - sums->tail(dim)).array().square();
  comm.Sum(m->m2.data(), static_cast<int>(dim));
  m->count = total;
  m->mean = sums->tail(dim);
}

MomentsReducer MakeMomentsReducer(Communicator& comm) {
  auto scratch = std::make_shared<Eigen::VectorXd>();
  return [&comm, scratch](BatchMoments* m) { ReduceMoments(comm, m, scratch.get()); };
}

MeanStd ReduceMeanStd(Communicator& comm, const float* values, int64_t count) {
  double sums[2] = {static_cast<double>(count), 0.0};
  for (int64_t i = 0; i < count; ++i) sums[1] += values[i];
  comm.Sum(sums, 2);
  MeanStd out;
  const double n = sums[0];
  if (n == 0.0) return out;
  out.mean = sums[1] / n;
  double sum_sq = 0.0;
  for (int64_t i = 0; i < count; ++i) {
    const double d = values[i] - out.mean;
    sum_sq += d * d;
  }
  comm.Sum(&sum_sq, 1);
  out.std = n > 1 ? std::sqrt(sum_sq / (n - 1)) : 0.0;
  return out;
}

void ReduceEpisodeStats(Communicator& comm, EpisodeStats* stats) {
  if (!comm.distributed()) return;
  std::vector<double> buffer = {static_cast<double>(stats->episodes),
                                static_cast<double>(stats->terminations), stats->return_sum,
                                stats->length_s_sum};
  buffer.insert(buffer.end(), stats->sums.begin(), stats->sums.end());
  comm.Sum(buffer.data(), static_cast<int>(buffer.size()));
  stats->episodes = static_cast<int>(std::lround(buffer[0]));
  stats->terminations = static_cast<int>(std::lround(buffer[1]));
  stats->return_sum = buffer[2];
  stats->length_s_sum = buffer[3];
  std::copy(buffer.begin() + 4, buffer.end(), stats->sums.begin());
}

void RequireSameOnEveryRank(Communicator& comm, uint64_t fingerprint, const std::string& what) {
  const std::vector<uint64_t> all = comm.AllGather(fingerprint);
  for (size_t r = 1; r < all.size(); ++r) {
    if (all[r] == all[0]) continue;
    char hex[2][17];
    std::snprintf(hex[0], sizeof hex[0], "%016llx", static_cast<unsigned long long>(all[0]));
    std::snprintf(hex[1], sizeof hex[1], "%016llx", static_cast<unsigned long long>(all[r]));
    throw std::runtime_error("rank " + std::to_string(r) + "'s " + what + " differs from rank 0's " +
                             "(fingerprint " + hex[1] + " vs " + hex[0] + "): every rank of a " +
                             "job must be started with the same --config, --set and files");
  }
}

uint64_t Fingerprint(const std::string& text) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace hmloco::rl
