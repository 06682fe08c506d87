// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tests' check of exact error messages.
#ifndef MANIFOLD_RECONSTRUCTION_TEST_INVALID_ARGUMENT_MESSAGE_H
#define MANIFOLD_RECONSTRUCTION_TEST_INVALID_ARGUMENT_MESSAGE_H

#include <stdexcept>
#include <string>

// The message of the std::invalid_argument that `run` throws, or "no error".
template <class F>
std::string message(F&& run)
{
  try {
    run();
  } catch(const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

#endif // MANIFOLD_RECONSTRUCTION_TEST_INVALID_ARGUMENT_MESSAGE_H
