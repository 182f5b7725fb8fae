// Given code of the assignment's scene (app/scene.h): its initScene (makeScene), and the builder that
// turns constructRobot's tables (asst4.cpp, where Task 4's rows go) into the robot's nodes.
#include "app/scene.h"

#include <algorithm>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

Scene makeScene(RobotParts parts) {
  Scene scene;
  scene.cube = std::make_shared<Geometry>(makeCubeMesh());
  scene.sphere = std::make_shared<Geometry>(makeSphereMesh(20, 10));
  scene.groundGeometry = std::make_shared<Geometry>(makeGroundMesh(kGroundHalfSize, kGroundY));

  scene.world = std::make_shared<SgRootNode>("world");
  scene.sky = std::make_shared<SgRbtNode>("sky", RigTForm(kSkyStart));
  scene.ground = std::make_shared<SgRbtNode>("ground");
  scene.ground->addChild(std::make_shared<MyShapeNode>(scene.groundGeometry, kGroundColor, Matrix4()));
  scene.world->addChild(scene.sky);
  scene.world->addChild(scene.ground);
  scene.robots.push_back(constructRobot(scene, scene.world, "robot1", RigTForm(Cvec3(-2, 1, 0)), kRobot1Color, parts));
  scene.robots.push_back(constructRobot(scene, scene.world, "robot2", RigTForm(Cvec3(2, 1, 0)), kRobot2Color, parts));
  return scene;
}

namespace {

// Beyond the course: where robotFromTables puts the nodes. It makes a robot's nodes in the order a
// traversal visits them, one after another in a chunk of memory that the robots built before it
// under the same parent share, so that drawing a crowd reads its nodes in order (at 1,000 robots,
// nodes spread over the heap made a frame ~5% slower; bench/README.md, "Frame"). A node is a
// shared_ptr's like any other: each keeps its chunk, which is freed with the last of them (a
// removed robot's room in a chunk is not used again).
class NodeChunk {
public:
  template <typename T>
  class Allocator {  // allocate_shared's: a node and its control block, in the chunk
  public:
    using value_type = T;
    explicit Allocator(std::shared_ptr<NodeChunk> chunk) : chunk_(std::move(chunk)) {}
    template <typename U>
    Allocator(const Allocator<U>& other) : chunk_(other.chunk()) {}
    const std::shared_ptr<NodeChunk>& chunk() const { return chunk_; }

    T* allocate(size_t n) { return static_cast<T*>(chunk_->allocate(n * sizeof(T), alignof(T))); }
    void deallocate(T* p, size_t) { chunk_->deallocate(p); }
    template <typename U>
    bool operator==(const Allocator<U>& other) const {
      return chunk_ == other.chunk();
    }
    template <typename U>
    bool operator!=(const Allocator<U>& other) const {
      return chunk_ != other.chunk();
    }

  private:
    std::shared_ptr<NodeChunk> chunk_;
  };

  explicit NodeChunk(size_t bytes) : bytes_(new unsigned char[bytes]), size_(bytes) {}

  // The chunk this thread is filling with the robots under `parent`, if it still has nodes and
  // `bytes` to spare; else a new one.
  static std::shared_ptr<NodeChunk> forRobotUnder(const std::shared_ptr<SgTransformNode>& parent, size_t bytes) {
    thread_local std::weak_ptr<NodeChunk> filling;
    thread_local std::weak_ptr<SgTransformNode> fillingFor;
    std::shared_ptr<NodeChunk> chunk = filling.lock();
    if (!chunk || fillingFor.lock() != parent || chunk->size_ - chunk->used_ < bytes) {
      chunk = std::make_shared<NodeChunk>(std::max(bytes, kBytes));
      filling = chunk;
      fillingFor = parent;
    }
    return chunk;
  }

  template <typename Node, typename... Args>
  static std::shared_ptr<Node> make(const std::shared_ptr<NodeChunk>& chunk, Args&&... args) {
    static_assert(alignof(Node) <= alignof(std::max_align_t), "a chunk's bytes are aligned as new's");
    return std::allocate_shared<Node>(Allocator<Node>(chunk), std::forward<Args>(args)...);
  }

private:
  static constexpr size_t kBytes = 256 * 1024;  // ~1,200 nodes

  void* allocate(size_t bytes, size_t alignment) {
    const size_t start = (used_ + alignment - 1) / alignment * alignment;
    // A node bigger than robotFromTables reckoned goes on the heap as usual.
    if (start + bytes > size_) return ::operator new(bytes);
    used_ = start + bytes;
    return bytes_.get() + start;
  }
  void deallocate(void* p) {  // a node's room in the chunk is freed with the chunk
    const auto* byte = static_cast<unsigned char*>(p);
    if (byte < bytes_.get() || byte >= bytes_.get() + size_) ::operator delete(p);
  }

  std::unique_ptr<unsigned char[]> bytes_;
  size_t size_, used_ = 0;
};

// What allocate_shared asks for a Node at most: the node, and its control block's vtable pointer,
// two counts and the allocator.
template <typename Node>
constexpr size_t nodeBytes() {
  return sizeof(Node) + 2 * sizeof(void*) + sizeof(NodeChunk::Allocator<Node>);
}

}  // namespace

std::shared_ptr<SgRbtNode> robotFromTables(const Scene& scene, const std::shared_ptr<SgTransformNode>& parent,
                                           const std::string& name, const RigTForm& rbt, const Cvec3& color,
                                           std::initializer_list<const std::vector<JointDesc>*> jointTables,
                                           std::initializer_list<const std::vector<ShapeDesc>*> shapeTables) {
  // The rows in table order, each with the joint it hangs from: 0 for the robot node, k + 1 for the
  // k-th joint row. A name is that of its latest row, which must come before the rows that use it.
  std::vector<const JointDesc*> joints;
  std::vector<const ShapeDesc*> shapes;
  std::vector<size_t> jointParent, shapeJoint;
  std::map<std::string, size_t> jointNumbers{{"", 0}};
  const auto jointNumbered = [&](const std::string& joint) {
    const auto found = jointNumbers.find(joint);
    if (found == jointNumbers.end())
      throw std::logic_error("constructRobot: no joint '" + joint + "' defined before its use");
    return found->second;
  };
  for (const auto* table : jointTables) {
    for (size_t i = 0; table && i < table->size(); ++i) {
      jointParent.push_back(jointNumbered((*table)[i].parent));
      joints.push_back(&(*table)[i]);
      jointNumbers[(*table)[i].name] = joints.size();
    }
  }
  for (const auto* table : shapeTables) {
    for (size_t i = 0; table && i < table->size(); ++i) {
      shapeJoint.push_back(jointNumbered((*table)[i].joint));
      shapes.push_back(&(*table)[i]);
    }
  }

  // The nodes, in the order a traversal visits them: a joint, its joints' subtrees in row order,
  // then its shapes in row order. Each node's children come in the same order as the rows.
  const std::shared_ptr<NodeChunk> chunk = NodeChunk::forRobotUnder(
      parent, (joints.size() + 1) * nodeBytes<SgRbtNode>() + shapes.size() * nodeBytes<MyShapeNode>());
  const std::function<void(SgRbtNode&, size_t)> addChildren = [&](SgRbtNode& node, size_t number) {
    std::vector<std::shared_ptr<SgNode>> children;
    for (size_t k = 0; k < joints.size(); ++k) {
      if (jointParent[k] != number) continue;
      auto joint = NodeChunk::make<SgRbtNode>(chunk, name + "/" + joints[k]->name, RigTForm(joints[k]->offset));
      addChildren(*joint, k + 1);
      children.push_back(joint);
    }
    for (size_t k = 0; k < shapes.size(); ++k) {
      if (shapeJoint[k] != number) continue;
      const ShapeDesc& s = *shapes[k];
      const Matrix4 affine = Matrix4::makeTranslation(s.center) * Matrix4::makeScale(s.scale);
      children.push_back(NodeChunk::make<MyShapeNode>(chunk, s.sphere ? scene.sphere : scene.cube, color, affine));
    }
    for (const auto& child : children) node.addChild(child);
  };
  auto robot = NodeChunk::make<SgRbtNode>(chunk, name, rbt);
  addChildren(*robot, 0);
  parent->addChild(robot);
  return robot;
}
