// Ctrl-C for the long-running commands (train, dataset, pretrain-ae, train-eds): while an
// InterruptScope lives, the first SIGINT or SIGTERM only sets its flag, so the command ends its
// current step and saves what it has (checkpoint, dataset, best model); a second signal ends the
// process (the default action). SIGTERM is what Slurm sends at a time limit or scancel (then
// SIGKILL after KillWait, 30 s by default) and what mpirun forwards to its ranks. The previous
// handlers come back when the scope ends, also on an exception.
#pragma once

#include <atomic>

namespace hmloco::app {

class InterruptScope {
 public:
  InterruptScope();  // clears the flag and installs the handler; one scope at a time
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

  // Set by the first SIGINT / SIGTERM; what the trainers and the recorder poll.
  const std::atomic<bool>& flag() const;
  bool requested() const { return flag().load(); }

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

}  // namespace hmloco::app
