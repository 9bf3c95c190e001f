// StoreError: every failure of the HDF5 store (missing file, not HDF5, missing dataset, wrong shape,
// HDF5 call failed). The message names the file, the dataset and what was expected.
#pragma once
#include <stdexcept>
#include <string>

namespace silo::store {

/// Thrown by StoreWriter and StoreReader; what() is a complete, user-facing sentence.
class StoreError : public std::runtime_error {
 public:
  /// An error with this message.
  explicit StoreError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace silo::store
