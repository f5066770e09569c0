#include "LabelOptimizerEngine.h"

#include <algorithm>
#include <utility>

namespace polycube
{
namespace optimizer
{
namespace
{

// Hamming distance, or limit + 1 as soon as it exceeds `limit`.
int Hamming(const std::vector<int>& a, const std::vector<int>& b, int limit)
{
  int d = 0;
  const size_t n = a.size();
  for (size_t i = 0; i < n; ++i)
  {
    d += a[i] != b[i];
    if (d > limit)
    {
      return d;
    }
  }
  return d;
}

} // namespace

void Engine::ImmuneSort(std::vector<Individual>& pool, int keep) const
{
  std::vector<int> order(pool.size());
  for (size_t i = 0; i < order.size(); ++i)
  {
    order[i] = static_cast<int>(i);
  }
  std::stable_sort(order.begin(), order.end(),
    [&pool](int a, int b) { return pool[a].fitness.total < pool[b].fitness.total; });
  const int limit = static_cast<int>(this->options.similarityThreshold * this->nt);
  std::vector<int> accepted, deferred;
  for (int i : order)
  {
    if (static_cast<int>(accepted.size()) >= keep)
    {
      break;
    }
    bool copy = false;
    for (int a : accepted)
    {
      if ((pool[a].hash == pool[i].hash && pool[a].labels == pool[i].labels) ||
        Hamming(pool[a].labels, pool[i].labels, limit) <= limit)
      {
        copy = true;
        break;
      }
    }
    (copy ? deferred : accepted).push_back(i);
  }
  for (int i : deferred)
  {
    if (static_cast<int>(accepted.size()) >= keep)
    {
      break;
    }
    accepted.push_back(i);
  }
  std::vector<Individual> kept;
  kept.reserve(accepted.size());
  for (int i : accepted)
  {
    kept.push_back(std::move(pool[i]));
  }
  pool.swap(kept);
}


void Archive::Offer(const Individual& ind)
{
  if (!ind.fitness.valid)
  {
    return;
  }
  for (const Individual& a : this->entries)
  {
    if (a.hash == ind.hash && a.labels == ind.labels)
    {
      return;
    }
  }
  const bool full = static_cast<int>(this->entries.size()) >= this->capacity;
  if (full && !(ind.fitness.total < this->entries.back().fitness.total))
  {
    return;
  }
  Individual copy;
  copy.labels = ind.labels;
  copy.fitness = ind.fitness;
  copy.hash = ind.hash;
  auto at = std::upper_bound(this->entries.begin(), this->entries.end(), copy.fitness.total,
    [](double value, const Individual& a) { return value < a.fitness.total; });
  this->entries.insert(at, std::move(copy));
  if (static_cast<int>(this->entries.size()) > this->capacity)
  {
    this->entries.pop_back();
  }
}

} // namespace optimizer
} // namespace polycube
