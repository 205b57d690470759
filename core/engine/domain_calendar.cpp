#include "core/engine/domain_calendar.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace vp {

void DomainCalendar::reset(std::vector<std::int32_t>* local_of, int expected) {
  local_of_ = local_of;
  expected_ = std::max(expected, 1);
  const int slots = std::max(expected + expected / 8, 16);
  queue_.reset_named(slots, expected_);
  free_.clear();
  for (int k = slots - 1; k >= 0; --k) free_.push_back(k);  // (the low slots first)
}

void DomainCalendar::rename(const std::vector<int>& new_of_old) {
  std::vector<std::pair<std::int32_t, double>> held;  // (new name, time), in the new names' order
  held.reserve(static_cast<std::size_t>(this->held()));
  for (int k = 0; k < queue_.size(); ++k) {
    std::int32_t body = queue_.name(k);
    if (body == EventQueue::kNoName) continue;
    if (static_cast<std::size_t>(body) < new_of_old.size()) body = new_of_old[static_cast<std::size_t>(body)];
    held.push_back({body, queue_.time_of(k)});
  }
  std::sort(held.begin(), held.end());
  std::vector<std::int32_t> names(held.size());
  std::vector<double> times(held.size());
  for (std::size_t k = 0; k < held.size(); ++k) {
    names[k] = held[k].first;
    times[k] = held[k].second;
    (*local_of_)[static_cast<std::size_t>(names[k])] = static_cast<std::int32_t>(k);
  }
  queue_.load_named(names, times);
  free_.clear();
  for (int k = queue_.size() - 1; k >= static_cast<int>(held.size()); --k) free_.push_back(k);
}

void DomainCalendar::update(int body, double time) {
  std::int32_t& local = (*local_of_)[static_cast<std::size_t>(body)];
  if (local >= 0) {
    queue_.update(local, time);
    if (std::isinf(time)) {  // let go: the slot (now at never) is named by no one
      queue_.set_name(local, EventQueue::kNoName);
      free_.push_back(local);
      local = -1;
    }
    return;
  }
  if (std::isinf(time)) return;
  if (free_.empty()) {  // a quarter more room (a rebuild: the order does not depend on the layout)
    const int old = queue_.size(), slots = old + old / 4 + 1;
    queue_.grow(slots);
    for (int k = slots - 1; k >= old; --k) free_.push_back(k);
  }
  local = free_.back();
  free_.pop_back();
  queue_.set_name(local, body);  // (while the slot is at never)
  queue_.update(local, time);
}

int DomainCalendar::top() const {
  const std::int32_t name = queue_.top_name();  // (never is not in the near heap: kNoName)
  return name == EventQueue::kNoName ? std::numeric_limits<int>::max() : name;
}

bool DomainCalendar::check() const {
  if (!queue_.check() || !local_of_) return false;
  std::size_t named = 0;
  for (int k = 0; k < queue_.size(); ++k) {
    const std::int32_t body = queue_.name(k);
    if (body == EventQueue::kNoName) {
      if (queue_.time_of(k) < std::numeric_limits<double>::infinity()) return false;
      continue;
    }
    ++named;
    if (body < 0 || static_cast<std::size_t>(body) >= local_of_->size() ||
        (*local_of_)[static_cast<std::size_t>(body)] != k ||
        !(queue_.time_of(k) < std::numeric_limits<double>::infinity()))
      return false;
  }
  return named + free_.size() == static_cast<std::size_t>(queue_.size());
}

}  // namespace vp
