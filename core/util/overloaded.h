#pragma once
// The lambdas of one std::visit as a single callable: std::visit(Overloaded{
// [](const A&) {...}, [](const B&) {...}}, v).

namespace nefbm {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace nefbm
