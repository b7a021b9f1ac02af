// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonFaceHash
 * @brief   Faces as sets of point ids, grouped by their smallest id, to find coincident faces.
 *
 * Private to ToonVTK's Filters module (not installed). Faces are added as point-id lists in any
 * order or winding; each is stored sorted, so two faces are equal when they use the same point
 * ids. Build() groups the faces by smallest point id with a counting sort (two passes over the
 * faces, no tree and no per-face allocation), after which Find() and FirstEqual() look at one
 * group only: the faces that share a smallest point, a handful on any mesh.
 *
 * Ids must lie in [0, numberOfPoints) given to Build(). Faces with no points are stored and never
 * found. Nothing here is thread safe while adding; after Build(), Find() and FirstEqual() only
 * read, and may run from several threads, each with its own scratch vector.
 */
#ifndef vtkToonFaceHash_h
#define vtkToonFaceHash_h

#include "vtkType.h"

#include <algorithm>
#include <vector>

class vtkToonFaceHash
{
public:
  void Reserve(vtkIdType faces, vtkIdType ids)
  {
    this->Offsets.reserve(faces + 1);
    this->Ids.reserve(ids);
  }

  /// Adds a face; returns its index (the order of adding).
  vtkIdType Add(vtkIdType npts, const vtkIdType* pts)
  {
    const size_t begin = this->Ids.size();
    this->Ids.insert(this->Ids.end(), pts, pts + npts);
    std::sort(this->Ids.begin() + begin, this->Ids.end());
    this->Offsets.push_back(static_cast<vtkIdType>(this->Ids.size()));
    return static_cast<vtkIdType>(this->Offsets.size()) - 2;
  }

  vtkIdType GetNumberOfFaces() const { return static_cast<vtkIdType>(this->Offsets.size()) - 1; }

  /// Groups the faces by smallest point id; call after the last Add().
  void Build(vtkIdType numberOfPoints)
  {
    const vtkIdType faces = this->GetNumberOfFaces();
    this->GroupOffsets.assign(numberOfPoints + 1, 0);
    for (vtkIdType f = 0; f < faces; ++f)
    {
      if (this->Offsets[f + 1] > this->Offsets[f])
      {
        ++this->GroupOffsets[this->Ids[this->Offsets[f]] + 1];
      }
    }
    for (vtkIdType p = 0; p < numberOfPoints; ++p)
    {
      this->GroupOffsets[p + 1] += this->GroupOffsets[p];
    }
    this->Groups.resize(this->GroupOffsets[numberOfPoints]);
    std::vector<vtkIdType> next(this->GroupOffsets.begin(), this->GroupOffsets.end() - 1);
    for (vtkIdType f = 0; f < faces; ++f)
    {
      if (this->Offsets[f + 1] > this->Offsets[f])
      {
        // Faces in the order they were added, so the first of equal faces comes first.
        this->Groups[next[this->Ids[this->Offsets[f]]]++] = f;
      }
    }
  }

  /// The first added face with the same point ids as pts (any order), or -1.
  vtkIdType Find(vtkIdType npts, const vtkIdType* pts, std::vector<vtkIdType>& scratch) const
  {
    if (npts <= 0)
    {
      return -1;
    }
    scratch.assign(pts, pts + npts);
    std::sort(scratch.begin(), scratch.end());
    const vtkIdType smallest = scratch[0];
    if (smallest < 0 || smallest + 1 >= static_cast<vtkIdType>(this->GroupOffsets.size()))
    {
      return -1;
    }
    for (vtkIdType g = this->GroupOffsets[smallest]; g < this->GroupOffsets[smallest + 1]; ++g)
    {
      const vtkIdType f = this->Groups[g];
      if (this->Equal(f, npts, scratch.data()))
      {
        return f;
      }
    }
    return -1;
  }

  /// The first added face equal to face f: f itself unless an earlier face repeats it.
  vtkIdType FirstEqual(vtkIdType f) const
  {
    const vtkIdType npts = this->Offsets[f + 1] - this->Offsets[f];
    if (npts == 0)
    {
      return f;
    }
    const vtkIdType* sorted = this->Ids.data() + this->Offsets[f];
    const vtkIdType smallest = sorted[0];
    for (vtkIdType g = this->GroupOffsets[smallest]; g < this->GroupOffsets[smallest + 1]; ++g)
    {
      const vtkIdType other = this->Groups[g];
      if (other >= f)
      {
        break;
      }
      if (this->Equal(other, npts, sorted))
      {
        return other;
      }
    }
    return f;
  }

private:
  bool Equal(vtkIdType f, vtkIdType npts, const vtkIdType* sorted) const
  {
    const vtkIdType begin = this->Offsets[f];
    return this->Offsets[f + 1] - begin == npts &&
      std::equal(sorted, sorted + npts, this->Ids.begin() + begin);
  }

  std::vector<vtkIdType> Offsets{ 0 }; // face f's sorted ids: Ids[Offsets[f], Offsets[f + 1])
  std::vector<vtkIdType> Ids;
  std::vector<vtkIdType> GroupOffsets; // faces whose smallest id is p: Groups[GroupOffsets[p]..]
  std::vector<vtkIdType> Groups;
};

#endif
