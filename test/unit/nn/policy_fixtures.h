// Policies for tests.
#pragma once

#include "hairl/nn/policy.h"

namespace hairl::test {

// A small flat policy (one 16-unit layer, a learned log-std vector): the
// shape of an expert, cheap to train.
inline PolicyConfig small_flat_policy() {
  PolicyConfig c;
  c.kind = PolicyKind::kFlat;
  c.actor_hidden = {16};
  c.critic_hidden = {16};
  c.log_std = LogStd::kParameter;
  return c;
}

}  // namespace hairl::test
