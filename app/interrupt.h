// Ctrl-C for the long-running commands (train, dataset, pretrain-ae, train-eds): while an
// InterruptScope lives, the first SIGINT only sets its flag, so the command ends its current step
// and saves what it has (checkpoint, dataset, best model); a second SIGINT ends the process (the
// default action). The previous handler comes back when the scope ends, also on an exception.
#pragma once

#include <atomic>

namespace hmloco::app {

class InterruptScope {
 public:
  InterruptScope();  // clears the flag and installs the handler; one scope at a time
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

  // Set by the first SIGINT; what the trainers and the recorder poll.
  const std::atomic<bool>& flag() const;
  bool requested() const { return flag().load(); }

 private:
  void (*previous_)(int);
};

}  // namespace hmloco::app
