#include <pybind11/numpy.h>

#include <atomic>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <cmath>
#include <cstring>

#include "binding_common.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/simulation.hpp"
#include "gaitcycle/walkers/builtin_models.hpp"

namespace gaitcycle::python {

const ModelRegistry& registry() {
  static const ModelRegistry builtin = walkers::builtin_registry();
  return builtin;
}

py::object to_python(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return py::none();
    case Json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case Json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case Json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case Json::value_t::number_float: {
      const double v = j.get<double>();
      return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
    }
    case Json::value_t::string:
      return py::str(j.get_ref<const std::string&>());
    case Json::value_t::array: {
      py::list list;
      for (const Json& item : j) list.append(to_python(item));
      return std::move(list);
    }
    case Json::value_t::object: {
      py::dict dict;
      for (const auto& [key, value] : j.items()) dict[py::str(key)] = to_python(value);
      return std::move(dict);
    }
    default:
      return py::none();
  }
}

py::array_t<double> to_numpy(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  if (v.size()) std::memcpy(a.mutable_data(), v.data(), sizeof(double) * v.size());
  return a;
}

py::object to_numpy(const Eigen::MatrixXd& m) {
  if (m.size() == 0) return py::none();
  py::array_t<double> a({m.rows(), m.cols()});
  auto r = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index k = 0; k < m.cols(); ++k) r(i, k) = m(i, k);
  return std::move(a);
}

std::string no_gait(const Problem& problem, const std::string& what) {
  return "no gait: " + problem.source + ": " + what;
}

void check_state(const Problem& problem, const Eigen::VectorXd& state) {
  check_dimensions(*problem.model, state, problem.params, "state");
}

Eigen::VectorXd initial_state(const Problem& problem, const std::optional<Eigen::VectorXd>& state) {
  if (state) {
    check_state(problem, *state);
    return *state;
  }
  if (problem.guess_state) return *problem.guess_state;
  const int n = problem.model->info().state_dim();
  throw InvalidInput(problem.source +
                     ": 'guess.state' is missing and no state was given (accepted: " +
                     std::to_string(n) + " numbers, the state just after heel strike)");
}

void run_interruptibly(const std::function<void(const StopRequest& should_stop)>& work) {
  std::atomic<bool> stop{false};
  const StopRequest should_stop = [&stop] { return stop.load(std::memory_order_relaxed); };
  std::exception_ptr error;
  std::optional<py::error_already_set> interrupt;
  {
    py::gil_scoped_release release;
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
    std::thread worker([&] {
      try {
        work(should_stop);
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_all();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished.wait_for(lock, std::chrono::milliseconds(100), [&] { return done; })) {
      if (interrupt) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) {
          interrupt.emplace();  // fetches the pending KeyboardInterrupt
          stop = true;
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupt) throw std::move(*interrupt);
  if (error) std::rethrow_exception(error);
}

std::string flags_as_keywords(std::string message,
                              const std::vector<std::pair<std::string, std::string>>& flags) {
  auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'; };
  for (const auto& [flag, keyword] : flags)
    for (std::size_t at = message.find(flag); at != std::string::npos; at = message.find(flag, at)) {
      const std::size_t end = at + flag.size();
      if (end < message.size() && word_char(message[end])) {
        at = end;
        continue;
      }
      message.replace(at, flag.size(), keyword);
      at += keyword.size();
    }
  return message;
}

}  // namespace gaitcycle::python
