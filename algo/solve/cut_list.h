// The cuts known before a solve (SolverOptions::initialCuts). They may number millions (the overlap pairs of a mesh
// with many candidates), and solves copy their options for each component, phase and alternative, so copies of a
// CutList share one list. A change to a shared list first makes the changed copy a list of its own.
#pragma once
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <vector>

#include "algo/arrangement/selection_cut.h"

namespace ql {

class CutList {
public:
  CutList() = default;
  CutList(std::vector<SelectionCut> cuts)
      : cuts_(cuts.empty() ? nullptr : std::make_shared<std::vector<SelectionCut>>(std::move(cuts))) {}
  CutList(std::initializer_list<SelectionCut> cuts) : CutList(std::vector<SelectionCut>(cuts)) {}

  // The cuts as a list (an empty one when there are none).
  const std::vector<SelectionCut>& list() const { return cuts_ ? *cuts_ : none(); }
  operator const std::vector<SelectionCut>&() const { return list(); }
  size_t size() const { return list().size(); }
  bool empty() const { return list().empty(); }
  const SelectionCut& operator[](size_t k) const { return list()[k]; }
  std::vector<SelectionCut>::const_iterator begin() const { return list().begin(); }
  std::vector<SelectionCut>::const_iterator end() const { return list().end(); }

  void push_back(SelectionCut cut) { own().push_back(std::move(cut)); }
  void clear() { cuts_.reset(); }
  // Empties this copy and returns its cuts (moved out when no other copy shares them, copied otherwise).
  std::vector<SelectionCut> take() {
    std::vector<SelectionCut> out;
    if (cuts_ && cuts_.use_count() == 1)
      out = std::move(*cuts_);
    else if (cuts_)
      out = *cuts_;
    cuts_.reset();
    return out;
  }

private:
  static const std::vector<SelectionCut>& none() {
    static const std::vector<SelectionCut> list;
    return list;
  }
  // The list, made this copy's own first when another copy shares it.
  std::vector<SelectionCut>& own() {
    if (!cuts_)
      cuts_ = std::make_shared<std::vector<SelectionCut>>();
    else if (cuts_.use_count() > 1)
      cuts_ = std::make_shared<std::vector<SelectionCut>>(*cuts_);
    return *cuts_;
  }

  std::shared_ptr<std::vector<SelectionCut>> cuts_;
};

} // namespace ql
