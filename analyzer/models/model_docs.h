// docs/gpu-models.md, generated from the loaded models: an overview table of
// each model's implied ALU:TEX balance, FLOPS and frame budget, then per model
// its key numbers, each with its confidence and source, and the reference
// targets that calibrate it. The hand-written parts (conventions, commentary,
// each model's main uncertainties) come from a prose file, so the numbers in
// the page cannot drift from the JSON (tests/unit/gpu_models_doc_test.cpp
// fails when the checked-in page differs from what this renders).
#pragma once

#include <string>

#include "core/result.h"
#include "models/gpu_model.h"

namespace tierlint {

// The page for `models`, with the hand-written parts of `prose` (the text of
// docs/gpu-models.prose.md, named `prose_file` in errors). The prose is split
// by marker lines:
//   <!-- section: header -->               the page's start (title, conventions)
//   <!-- section: overview -->             after the overview table
//   <!-- section: model ID -->             after model ID's table
//   <!-- section: model ID (SUFFIX) -->    the same, SUFFIX also shown in its heading
// Text before the first marker is for the prose file's editors and not copied.
// A marker naming a model that is not loaded, an unknown section or a section
// given twice is an error naming the prose file's line. A model without a
// section gets its generated part only: adding a model file needs no prose.
Result<std::string> GpuModelsMarkdown(const ModelSet& models, const std::string& prose,
                                      const std::string& prose_file);

}  // namespace tierlint
