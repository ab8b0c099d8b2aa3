#pragma once
/// \file
/// MOT metrics as a JSON object with TrackEval's names: scores as fractions in [0, 1], counts as
/// integers, and the per-threshold HOTA_alpha, DetA_alpha, AssA_alpha arrays.

#include <nlohmann/json.hpp>

#include "agrimot/eval/hota.hpp"
#include "agrimot/eval/mot_metrics.hpp"

namespace agrimot::io {

/// `{"HOTA": ..., "DetA": ..., ..., "IDFN": ..., "HOTA_alpha": [19 values], ...}`, keys in the
/// order TrackEval prints them. HOTA, DetA, ... are means over the 19 thresholds; HOTA(0) and
/// LocA(0) are the values at α = 0.05.
inline nlohmann::ordered_json mot_result_json(const MotResult& r) {
  const HotaResult& h = r.hota;
  const AlphaArray<double> hota = h.hota();
  const AlphaArray<double> det_a = h.det_a();
  nlohmann::ordered_json j;
  j["HOTA"] = alpha_mean(hota);
  j["DetA"] = alpha_mean(det_a);
  j["AssA"] = alpha_mean(h.ass_a);
  j["LocA"] = alpha_mean(h.loc_a);
  j["DetRe"] = alpha_mean(h.det_re());
  j["DetPr"] = alpha_mean(h.det_pr());
  j["AssRe"] = alpha_mean(h.ass_re);
  j["AssPr"] = alpha_mean(h.ass_pr);
  j["HOTA(0)"] = hota[0];
  j["LocA(0)"] = h.loc_a[0];
  j["OWTA"] = alpha_mean(h.owta());
  const ClearResult& c = r.clear;
  j["MOTA"] = c.mota();
  j["MOTP"] = c.motp();
  j["MODA"] = c.moda();
  j["IDSW"] = c.idsw;
  j["FP"] = c.fp;
  j["FN"] = c.fn;
  j["MT"] = c.mt;
  j["PT"] = c.pt;
  j["ML"] = c.ml;
  j["Frag"] = c.frag;
  const IdentityResult& i = r.identity;
  j["IDF1"] = i.idf1();
  j["IDP"] = i.idp();
  j["IDR"] = i.idr();
  j["IDTP"] = i.idtp;
  j["IDFP"] = i.idfp;
  j["IDFN"] = i.idfn;
  j["HOTA_alpha"] = hota;
  j["DetA_alpha"] = det_a;
  j["AssA_alpha"] = h.ass_a;
  return j;
}

}  // namespace agrimot::io
