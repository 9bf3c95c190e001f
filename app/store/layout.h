// The names in run.h5, in one place (docs/store.md describes the layout; keep the two in step).
#pragma once

namespace silo::store::layout {

inline constexpr const char* kScene = "/scene";                   ///< group; attributes = scene parameters
inline constexpr const char* kSpacetime = "/spacetime";
inline constexpr const char* kSpacetimeVy = "/spacetime/vy";      ///< [time x height], extendible
inline constexpr const char* kSpacetimePhi = "/spacetime/phi";    ///< [time x height], extendible, optional
inline constexpr const char* kSpacetimeTime = "/spacetime/time";  ///< [time], extendible
inline constexpr const char* kSpacetimeHeight = "/spacetime/height";  ///< [height]
inline constexpr const char* kDischarge = "/discharge";
inline constexpr const char* kDischargeTime = "/discharge/time";   ///< [exit] float64, s
inline constexpr const char* kDischargeCount = "/discharge/count"; ///< [exit] int64, cumulative
inline constexpr const char* kDischargeTag = "/discharge/tag";     ///< [exit] int32
inline constexpr const char* kFrames = "/frames";                  ///< groups /frames/000000, ...
inline constexpr const char* kWaves = "/waves";                    ///< attributes: global wave numbers
inline constexpr const char* kWavesStatic = "/waves_static";      ///< the same for the opening front and static traces
inline constexpr const char* kWaveFronts = "/waves/fronts";        ///< group of parallel 1D datasets
inline constexpr const char* kCheckpoint = "/checkpoint";          ///< replaced on every checkpoint
/// The checkpoint before /checkpoint, kept in an unfinished file until the next one is complete (a kill
/// while /checkpoint is replaced leaves one of the two whole; app/store/store_cut_back.h). Deleted by close().
inline constexpr const char* kCheckpointPrevious = "/checkpoint_previous";
/// A checkpoint being written (renamed to /checkpoint when complete).
inline constexpr const char* kCheckpointNew = "/checkpoint_new";
inline constexpr int kFrameNameDigits = 6;                         ///< /frames/000042

/// Root attribute naming the layout version, so readers can tell our files from foreign ones.
/// silo-run-2 (since issue 14): /scene text values are plain ("default"), lists are float64 arrays.
/// silo-run-1: they were TOML text ("\"default\"", "[]"); StoreReader::scene_text_is_quoted() says which.
inline constexpr const char* kFormatAttribute = "silo_format";
inline constexpr const char* kFormatValue = "silo-run-2";
inline constexpr const char* kFormatValueQuotedScene = "silo-run-1";

}  // namespace silo::store::layout
