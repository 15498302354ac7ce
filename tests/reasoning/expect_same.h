// One check that two diagnoses are the same, field by field, for the tests
// that run a pass twice (after other passes, or in other threads).
#pragma once

#include <gtest/gtest.h>

#include "reasoning/diagnosis.h"

namespace pegaso {

inline void expectSame(const Diagnosis& a, const Diagnosis& b) {
  EXPECT_EQ(a.consistent, b.consistent);
  EXPECT_EQ(a.best.event, b.best.event);
  EXPECT_EQ(a.best.probability, b.best.probability);
  EXPECT_EQ(a.state, b.state);
  EXPECT_EQ(a.state_posterior, b.state_posterior);
  EXPECT_EQ(a.evidence, b.evidence);
  ASSERT_EQ(a.alternatives.size(), b.alternatives.size());
  for (size_t i = 0; i < a.alternatives.size(); ++i)
    EXPECT_EQ(a.alternatives[i].event, b.alternatives[i].event);
}

}  // namespace pegaso
