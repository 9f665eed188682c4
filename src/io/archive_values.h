// Reading a checkpoint's entries with messages that name the file and the
// entry (private to src/io).
#pragma once

#include <torch/torch.h>

#include <string>
#include <utility>
#include <vector>

#include "hairl/core/text.h"
#include "hairl/io/checked_file.h"

namespace hairl {

// The entry `key` of `archive` as a T; throws CheckpointError naming `path`
// and `key` when it is missing or of another type. `what` is the file's
// kind in words ("policy checkpoint").
template <class T>
T read_value(torch::serialize::InputArchive& archive, const std::string& path,
             const char* key, const std::string& what) {
  c10::IValue value;
  bool found = false;
  try {
    found = archive.try_read(key, value);
  } catch (const std::exception&) {
  }
  if (!found) {
    throw CheckpointError("checkpoint '" + path + "' has no '" + key +
                          "' entry: not a complete hairl " + what);
  }
  try {
    return value.to<T>();
  } catch (const c10::Error&) {
    throw CheckpointError("checkpoint '" + path + "': entry '" + key +
                          "' has the wrong type");
  }
}

// The double tensor `key` of `archive`, of `shape`; CheckpointError naming
// `path` and `key` otherwise.
inline torch::Tensor read_tensor(torch::serialize::InputArchive& archive,
                                 const std::string& path, const char* key,
                                 const std::vector<int64_t>& shape) {
  torch::Tensor t;
  bool found = false;
  try {
    found = archive.try_read(key, t);
  } catch (const std::exception&) {
  }
  if (!found || t.sizes().vec() != shape || t.scalar_type() != torch::kDouble) {
    throw CheckpointError("checkpoint '" + path + "': entry '" + key +
                          "' is missing or of another shape or type");
  }
  return t;
}

// Loads the module archive `key` of `archive` into `module`, whose
// configuration says what its weights' shapes are: Module::load replaces
// tensors whatever their shapes, so they are checked. Throws
// CheckpointError naming `path` and the weight that differs.
inline void load_module(torch::serialize::InputArchive& archive,
                        const std::string& path, const char* key,
                        torch::nn::Module& module) {
  std::vector<std::pair<std::string, std::vector<int64_t>>> shapes;
  for (const auto& item : module.named_parameters()) {
    shapes.emplace_back(item.key(), item.value().sizes().vec());
  }
  for (const auto& item : module.named_buffers()) {
    shapes.emplace_back(item.key(), item.value().sizes().vec());
  }
  try {
    torch::serialize::InputArchive weights;
    archive.read(key, weights);
    module.load(weights);
    auto loaded = module.named_parameters();
    auto buffers = module.named_buffers();
    for (const auto& [name, shape] : shapes) {
      const torch::Tensor* t = loaded.find(name);
      if (t == nullptr) t = buffers.find(name);
      if (t == nullptr || t->sizes().vec() != shape) {
        throw CheckpointError("checkpoint '" + path +
                              "': the weights do not match its network "
                              "configuration ('" +
                              name + "' differs)");
      }
    }
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    throw CheckpointError("checkpoint '" + path +
                          "': the weights do not match its network "
                          "configuration or are damaged (" +
                          first_line(e.what()) + ")");
  }
}

}  // namespace hairl
