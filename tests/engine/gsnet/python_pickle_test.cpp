// graspscope: tests/engine/gsnet/python_pickle_test.cpp — the torch-free unpickler on what
// graspscope's own weight files hold: a TorchScript module is NEWOBJ of its class, then BUILD with
// a dict of its attributes (tensors and nested modules), which must become the object's entries.
#include "engine/gsnet/python_pickle.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace graspscope::gsnet {
namespace {

std::vector<char> bytes(const std::string& s) {
  return {s.begin(), s.end()};
}

// BINUNICODE of a short string.
std::string text(const std::string& s) {
  return "X" + std::string(1, static_cast<char>(s.size())) + std::string(3, '\0') + s;
}

TEST(PythonPickle, BuildGivesAModuleItsAttributes) {
  // __torch__.Module() with {'training': True, 'inner': __torch__.M2() with {'k': 7}}
  const std::string inner = "c__torch__\nM2\n)\x81}" + text("k") + "K\x07sb";
  const std::string pickle =
      "\x80\x02"
      "c__torch__\nModule\n)\x81}(" +
      text("training") + "\x88" + text("inner") + inner + "ub.";
  const PyRef root = unpickle(bytes(pickle), "module.pkl");
  ASSERT_EQ(root->kind, PyValue::Kind::Object);
  EXPECT_EQ(root->text, "__torch__.Module");
  ASSERT_EQ(root->entries.size(), 2u);
  const auto training = root->find("training");
  ASSERT_TRUE(training);
  EXPECT_EQ(training->kind, PyValue::Kind::Bool);
  const auto nested = root->find("inner");
  ASSERT_TRUE(nested);
  ASSERT_EQ(nested->kind, PyValue::Kind::Object);
  const auto k = nested->find("k");
  ASSERT_TRUE(k);
  EXPECT_EQ(k->integer, 7);
}

TEST(PythonPickle, BuildStateThatHoldsTheObjectIsRefused) {
  // obj = M(); obj.__setstate__({'self': obj}) through the memo: a cycle, never freed.
  const std::string pickle =
      "\x80\x02"
      "c__torch__\nM\n)\x81q\x01}" +
      text("self") +
      "h\x01"
      "sb.";
  try {
    (void)unpickle(bytes(pickle), "cycle.pkl");
    ADD_FAILURE() << "no exception";
  } catch (const TorchSaveError& e) {
    EXPECT_NE(std::string(e.what()).find("holds itself"), std::string::npos) << e.what();
  }
}

TEST(PythonPickle, BuildOfAnythingButADictStateIsIgnored) {
  // An OrderedDict's _metadata-style state on a non-object is not needed and not an error.
  const std::string pickle =
      "\x80\x02"
      "ccollections\nOrderedDict\n)R}" +
      text("a") + "K\x01sb.";
  const PyRef root = unpickle(bytes(pickle), "ordered.pkl");
  EXPECT_EQ(root->kind, PyValue::Kind::Dict);
  EXPECT_TRUE(root->entries.empty());
}

}  // namespace
}  // namespace graspscope::gsnet
