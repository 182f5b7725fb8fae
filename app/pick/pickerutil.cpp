// The course's utilities of the picking visitor (picker.h), given: the constructor, addToMap and
// find (the map from ID to SgRbtNode), idToColor and colorToId (app/pick/idcolor.h). The task's visits
// and getRbtNodeAtXY are in picker.cpp; the path of the drawing clicked is app/pick/idpass.cpp's.
#include "picker.h"

#include <stdexcept>
#include <string>
#include <utility>

using namespace std;

Picker::Picker(const RigTForm& initialRbt, const ShaderState& curSS, ColorBits bits, ShapeCuller* culler)
    : idCounter_(0), drawer_(initialRbt, curSS, nullptr, culler), bits_(bits) {}

Picker::~Picker() = default;

void Picker::addToMap(int id, shared_ptr<SgRbtNode> node) {
  if (id <= 0)
    throw logic_error("Picker::addToMap: ID " + to_string(id) +
                      " is the background's (the pass clears to ID 0): number the shapes from 1");
  if (id > bits_.maxId())
    throw runtime_error("picking: the scene has more than " + to_string(bits_.maxId()) +
                        " shapes, more than this framebuffer's " + to_string(bits_.r) + "/" + to_string(bits_.g) + "/" +
                        to_string(bits_.b) + " colour bits can number");
  // IDs come in increasing order (one per shape): the hint at the end saves the tree's search.
  idToRbtNode_.insert_or_assign(idToRbtNode_.end(), id, std::move(node));
}

shared_ptr<SgRbtNode> Picker::find(int id) {
  const auto found = idToRbtNode_.find(id);
  return found == idToRbtNode_.end() ? nullptr : found->second;
}

Cvec3 Picker::idToColor(int id) const { return encodeIdColor(id, bits_); }

int Picker::colorToId(const PackedPixel& p) const { return static_cast<int>(decodeIdColor(p, bits_)); }
