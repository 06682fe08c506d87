// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The CI runs the fast tests twice: in the release build, then under
// AddressSanitizer and UndefinedBehaviorSanitizer, where a few tests take
// minutes each (the dynamic-dimension kernel and the repair of SO(3) about
// 8 minutes apiece). Those skip there, saying why; the release pass runs them.
#ifndef MANIFOLD_RECONSTRUCTION_TEST_SANITIZERS_H
#define MANIFOLD_RECONSTRUCTION_TEST_SANITIZERS_H

#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#define MR_UNDER_SANITIZERS 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MR_UNDER_SANITIZERS 1
#endif
#endif

#ifdef MR_UNDER_SANITIZERS
#define MR_SKIP_UNDER_SANITIZERS(why) GTEST_SKIP() << "skipped under the sanitizers: " << why
#else
#define MR_SKIP_UNDER_SANITIZERS(why) static_cast<void>(0)
#endif

#endif // MANIFOLD_RECONSTRUCTION_TEST_SANITIZERS_H
