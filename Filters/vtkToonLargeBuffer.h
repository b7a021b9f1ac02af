// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonLargeBuffer
 * @brief   Uninitialised memory for the per-surface arrays of millions of items, on 2 MiB
 *          pages where the system has them.
 *
 * Private to ToonVTK (not installed; the Rendering module's .cxx files read it too). A block
 * of at least LargeBytes is aligned to 2 MiB and, on Linux, marked MADV_HUGEPAGE, so that its
 * first touch takes one page fault per 2 MiB instead of one per 4 KiB; smaller blocks are
 * plain std::malloc. Either kind is released with std::free(), so a block can be handed to a
 * VTK array (SetArray() with VTK_DATA_ARRAY_FREE), which is what Resize() does.
 *
 * The items are not initialised (no constructor runs, and no destructor: only types that need
 * none); every item is written, or constructed in place, before it is read. Allocation failure
 * gives a null pointer (Resize() then leaves the array empty).
 */
#ifndef vtkToonLargeBuffer_h
#define vtkToonLargeBuffer_h

#include "vtkAbstractArray.h"
#include "vtkType.h"

#include <cstdlib>
#include <memory>
#include <type_traits>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace vtkToonLargeBuffer
{
/// Blocks of this many bytes or more go on 2 MiB pages.
constexpr std::size_t LargeBytes = std::size_t(4) << 20;
constexpr std::size_t HugePage = std::size_t(2) << 20;

/// Memory for count items of T, not initialised; released with std::free().
template <typename T>
T* Allocate(std::size_t count)
{
  static_assert(std::is_trivially_destructible<T>::value, "vtkToonLargeBuffer holds plain items");
  const std::size_t bytes = count * sizeof(T);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= LargeBytes)
  {
    void* block = nullptr;
    const std::size_t rounded = (bytes + HugePage - 1) / HugePage * HugePage;
    if (posix_memalign(&block, HugePage, rounded) != 0)
    {
      return nullptr;
    }
    madvise(block, rounded, MADV_HUGEPAGE); // a hint: without it the block still works
    return static_cast<T*>(block);
  }
#endif
  return static_cast<T*>(std::malloc(bytes > 0 ? bytes : 1));
}

struct FreeDeleter
{
  void operator()(void* block) const { std::free(block); }
};

/// An owned block of items of T.
template <typename T>
using Pointer = std::unique_ptr<T[], FreeDeleter>;

template <typename T>
Pointer<T> Make(std::size_t count)
{
  return Pointer<T>(Allocate<T>(count));
}

/**
 * Gives a VTK AOS array (vtkIdTypeArray, vtkUnsignedCharArray...) tuples tuples of components
 * values each in a new block of this kind, not initialised; returns its first value.
 */
template <typename ArrayT>
auto* Resize(ArrayT* array, int components, vtkIdType tuples)
{
  using Value = typename ArrayT::ValueType;
  const vtkIdType values = static_cast<vtkIdType>(components) * tuples;
  Value* block = Allocate<Value>(static_cast<std::size_t>(values));
  array->SetNumberOfComponents(components);
  if (!block)
  {
    array->SetNumberOfTuples(0);
    return static_cast<Value*>(nullptr);
  }
  array->SetArray(block, values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return block;
}
}

#endif
