#pragma once
/// @file
/// Name -> factory map of walker models. The core knows no walker by name: the walkers in
/// problems/ register themselves (register_builtin_models), and a user adds their own the
/// same way before loading a problem file that names it.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/hybrid_model.hpp"

namespace gaitcycle {

/// Makes models by name. Filled once, then only read: concurrent create() calls on a
/// registry that nobody modifies are safe if its factories are (the built-in ones are).
class ModelRegistry {
 public:
  /// Makes a new model.
  using Factory = std::function<std::shared_ptr<const HybridModel>()>;

  /// Registers (or replaces) a model under `name`.
  void add(const std::string& name, Factory factory);

  /// Creates the model, or throws InvalidInput listing the registered names.
  std::shared_ptr<const HybridModel> create(const std::string& name) const;

  /// The registered names, sorted.
  std::vector<std::string> names() const;

 private:
  std::map<std::string, Factory> factories_;
};

}  // namespace gaitcycle
