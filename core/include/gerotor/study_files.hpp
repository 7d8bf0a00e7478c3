// The shard files of a study (sweep/map --json, tolerance/optimize --run): reading them, telling which
// study they hold, checking that they belong together and merging them (docs/exploration.md §Shards).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gerotor/optimize.hpp"
#include "gerotor/result.hpp"
#include "gerotor/sweep.hpp"
#include "gerotor/tolerance.hpp"

namespace gerotor {

/// A shard file: its name as given (for messages) and its text.
struct StudyFile {
  std::string name;
  std::string text;
};

/// Reads the files (each at most 1 GiB); throws FileError (file_io.hpp) for one that cannot be read.
std::vector<StudyFile> read_study_files(const std::vector<std::string>& paths);

enum class StudyFileKind {
  sweep,             ///< "gerotor-studio-sweep": a sweep or a map (sweep_to_json)
  tolerance_run,     ///< "gerotor-studio-tolerance-run" (tolerance_run_to_json)
  optimization_run,  ///< "gerotor-studio-optimization-run" (optimization_run_to_json)
  unknown,           ///< anything else, malformed JSON included
};
/// The kind of study a file holds, from its "format" key.
StudyFileKind study_file_kind(const std::string& text);
/// "error: FILE: not a shard file of gerotor (expected …)\n" for a file of an unknown kind.
std::string unknown_study_file_message(const std::string& name);

/// The merge of the shard files of one study.
template <class Run>
struct MergedStudy {
  std::optional<Run> run;                  ///< the whole study; empty when a file is wrong or they do not belong together
  std::string failed;                      ///< the file the diagnostics are about, or every file's name joined by ", "
  Diagnostics diagnostics;                 ///< why there is no run
  std::vector<std::string> cancelled_files;  ///< shards that were stopped by a cancel (the merged study is then partial)
};

/// Reads every file as a shard of a sweep or map and joins them (merge_sweeps).
MergedStudy<SweepResult> merge_sweep_files(const std::vector<StudyFile>& files);
/// Reads every file as a shard of a tolerance study and joins them (merge_tolerance_runs).
MergedStudy<ToleranceRun> merge_tolerance_files(const std::vector<StudyFile>& files);
/// Reads every file as an island of an optimisation and joins them (merge_optimization_runs).
MergedStudy<OptimizationRun> merge_optimization_files(const std::vector<StudyFile>& files);

/// "partial: merged study incomplete: 1 of 4 shard file(s) were cancelled …\n"; empty when none was.
std::string cancelled_shards_message(const std::vector<std::string>& cancelled_files, std::size_t shard_files);

}  // namespace gerotor
