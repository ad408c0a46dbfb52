// Tests of numeric/proof/certificate: the verdict is `certified` only when every search certified
// and the forms agreed, `fails` on a witness or a form disagreement, `undecided` (with `left`)
// when a search did not finish; never `holds`.
#include "numeric/proof/certificate.hpp"

#include <gtest/gtest.h>

namespace ppfxt::numeric {
namespace {

MaxSearchResult search(SearchOutcome o) {
  MaxSearchResult s;
  s.outcome = o;
  s.boxes = 7;
  s.max_depth = 3;
  if (o == SearchOutcome::undecided) {
    s.stop_reason = "box budget";
    s.left_boxes = 2;
    s.left_hull = {{0.25, 0.75}};
  }
  return s;
}

ClaimResult finished(const CertificateBuilder& b) { return b.finish(ClaimResult{}); }

TEST(Certificate, CertifiedOnlyWhenEverySearchCertified) {
  CertificateBuilder b;
  b.add_search("core", search(SearchOutcome::certified), {"v"});
  b.add_search("tail", search(SearchOutcome::certified), {"v"});
  const ClaimResult r = finished(b);
  ASSERT_TRUE(r.verdict.has_value());
  EXPECT_EQ(*r.verdict, Verdict::certified);
  EXPECT_EQ(r.samples, 14u);
  EXPECT_TRUE(r.certificate["left"].is_null());
}

TEST(Certificate, AnUnfinishedSearchIsUndecidedWithWhatIsLeft) {
  CertificateBuilder b;
  b.add_search("core", search(SearchOutcome::certified), {"v"});
  b.add_search("tail", search(SearchOutcome::undecided), {"v"});
  const ClaimResult r = finished(b);
  EXPECT_EQ(*r.verdict, Verdict::undecided);
  ASSERT_EQ(r.certificate["left"].size(), 1u);
  EXPECT_EQ(r.certificate["left"][0]["reason"], "tail: box budget");
  EXPECT_EQ(r.certificate["left"][0]["boxes"], 2);
  EXPECT_EQ(r.certificate["left"][0]["union"]["v"], nlohmann::json::array({0.25, 0.75}));
}

TEST(Certificate, AWitnessFailsEvenBesideUnfinishedSearches) {
  CertificateBuilder b;
  b.add_search("core", search(SearchOutcome::undecided), {"v"});
  b.witness = {{"point", {{"v", 1.0}}}};
  const ClaimResult r = finished(b);
  EXPECT_EQ(*r.verdict, Verdict::fails);
  EXPECT_EQ(r.witness["point"]["v"], 1.0);
}

TEST(Certificate, AFormDisagreementFails) {
  CertificateBuilder b;
  b.add_search("core", search(SearchOutcome::certified), {"v"});
  FormAgreement forms;
  forms.add(mp50(1), mp50(2), mp50(1), [] { return nlohmann::json{{"v", 1}}; });
  b.add_form_check(forms);
  const ClaimResult r = finished(b);
  EXPECT_EQ(*r.verdict, Verdict::fails);
  EXPECT_FALSE(r.witness.is_null());
}

TEST(Certificate, RangeJsonWritesAnInfiniteEndAsNull) {
  EXPECT_EQ(range_json(0, 1), nlohmann::json::array({0, 1}));
  EXPECT_TRUE(range_json(0, std::numeric_limits<double>::infinity())[1].is_null());
}

}  // namespace
}  // namespace ppfxt::numeric
