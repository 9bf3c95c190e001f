// Units and a one-line description of every dataset silo writes into run.h5, in one table: each dataset
// carries them as its `units` and `description` string attributes, so h5py, xarray and h5dump users see
// what a number is without the docs (docs/store.md, "Units and descriptions").
//
// The units rule: SI units in UDUNITS spelling ("m", "s", "m/s", "rad/s", "N", "N m"); "1" for
// dimensionless numbers and counts (volume fraction, running exit count, polarity, detections); ""
// (present but empty) for identifiers and labels that are not quantities (particle tags, front ids,
// front kind). Every dataset has both attributes, so a script can read them without checking.
// Attributes cannot carry attributes: a number attribute's name ends in its unit instead (time_s,
// speed_m_per_s, frequency_hz, particles.youngs_modulus_pa); counts and flags have no suffix.
#pragma once
#include <hdf5.h>

#include <string_view>

namespace silo::store {

/// What one dataset holds.
struct DatasetNote {
  const char* units;        ///< see the file comment ("" for identifiers)
  const char* description;  ///< one short line
};

/// The tables of run.h5 whose datasets have notes; the same name can mean different things in two tables.
enum class DatasetTable { Spacetime, Discharge, Frame, Fronts, LiveFronts, Checkpoint };

/// The note of dataset `name` (its last path component) in `table`. Throws StoreError if the table has
/// no such dataset: a dataset added to the writer without a note fails its first write (and its test).
const DatasetNote& dataset_note(DatasetTable table, std::string_view name);

/// Write the note of (table, name) as the `units` and `description` attributes of `dataset`, as
/// fixed-length UTF-8 strings: variable-length ones live in the file's global heap, and with them on
/// the extendible datasets 5 of 600 kills in StoreCrash.DISABLED_KillAtRandomTimesStress left an
/// unreadable file (truncated, or /spacetime/time shorter than vy); fixed-length: 0 of 600.
void describe_dataset(hid_t dataset, DatasetTable table, std::string_view name);

}  // namespace silo::store
