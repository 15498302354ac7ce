#include "vision/annotate.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <string>

namespace pegaso::vision {
namespace {

const cv::Scalar kText(255, 255, 255), kShadow(0, 0, 0), kOutline(0, 255, 0), kUnnamed(0, 200, 255),
    kTool(255, 0, 255);

void label(cv::Mat& img, const std::string& text, cv::Point at, double scale = 0.45) {
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kShadow, 3, cv::LINE_AA);
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kText, 1, cv::LINE_AA);
}

// The outline of the pixels of `ids` that view `v` saw.
std::vector<std::vector<cv::Point>> outline(const Cloud& cloud, const std::vector<int>& ids, int v,
                                            cv::Size size) {
  cv::Mat mask = cv::Mat::zeros(size, CV_8U);
  for (int i : ids)
    if (cloud.points[i].view == v) mask.at<uint8_t>(cloud.points[i].v, cloud.points[i].u) = 255;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  return contours;
}

std::string placeName(const SceneSpec& spec, const Perception& p, const Place& place) {
  switch (place.kind) {
    case Place::Kind::kLandmark:
      return spec.landmarks[place.index].name;
    case Place::Kind::kGround:
      return "ground";
    case Place::Kind::kDetection:
      return p.naming[place.index] >= 0 ? spec.payloads[p.naming[place.index]].name : "?";
    case Place::Kind::kHome:
      return "l0";
    case Place::Kind::kLost:
      return "lost";
    case Place::Kind::kHeld:
      return "held";
    case Place::Kind::kUnknown:
      return "unknown";
  }
  return "?";
}

}  // namespace

cv::Mat annotate(const std::vector<View>& views, const Perception& p, const SceneSpec& spec) {
  std::vector<cv::Mat> panels;
  for (size_t v = 0; v < views.size(); ++v) {
    cv::Mat img = views[v].bgr.clone();
    for (size_t k = 0; k < p.detections.objects.size(); ++k) {
      const Detection& d = p.detections.objects[k];
      auto contours = outline(p.cloud, d.point_ids, static_cast<int>(v), img.size());
      double area = 0;
      for (const auto& c : contours) area += cv::contourArea(c);
      if (area < 30) continue;  // a sliver: its label would only hide the others
      const bool named = p.naming[k] >= 0;
      cv::drawContours(img, contours, -1, named ? kOutline : kUnnamed, 1);
      cv::Rect box = cv::boundingRect(contours[0]);
      for (const auto& c : contours) box |= cv::boundingRect(c);
      const std::string name = named ? spec.payloads[p.naming[k]].name : "?";
      label(img, name + " " + shapeName(d.shape),
            {box.x + box.width + 3, box.y + box.height / 2 + 4}, 0.4);
    }
    const Effector& e = p.detections.effector;
    if (e.seen && views[v].camera.worldToCamera(e.tip)[2] > 0) {
      cv::Point2d q = views[v].camera.project(e.tip);
      cv::drawMarker(img, q, kTool, cv::MARKER_CROSS, 12, 2);
      label(img, "ee", cv::Point(q) + cv::Point(8, -6));
    }
    label(img, views[v].name, {8, 20}, 0.6);
    panels.push_back(img);
  }
  cv::Mat row;
  if (panels.empty()) return {};
  cv::hconcat(panels, row);

  // The panel: relations in words.
  std::vector<std::string> lines;
  const Relations& r = p.relations;
  for (size_t k = 0; k < p.detections.objects.size(); ++k) {
    const std::string name = p.naming[k] >= 0 ? spec.payloads[p.naming[k]].name : "?";
    lines.push_back(name + (r.support[k].kind == Place::Kind::kHeld
                                ? " held"
                                : " on " + placeName(spec, p, r.support[k])));
  }
  lines.push_back("ee at " + placeName(spec, p, r.effector));
  if (!p.identification.ambiguous.empty()) {
    std::string s = "cannot tell apart:";
    for (int x : p.identification.ambiguous) s += " " + spec.payloads[x].name;
    lines.push_back(s);
  }
  const int per_column = 6, line_height = 18;
  const int columns = static_cast<int>((lines.size() + per_column - 1) / per_column);
  cv::Mat text(per_column * line_height + 10, row.cols, CV_8UC3, cv::Scalar(40, 40, 40));
  for (size_t i = 0; i < lines.size(); ++i) {
    const int col = static_cast<int>(i) / per_column, line = static_cast<int>(i) % per_column;
    label(text, lines[i],
          {10 + col * std::max(160, row.cols / std::max(1, columns)), 18 + line * line_height});
  }
  cv::Mat out;
  cv::vconcat(row, text, out);
  return out;
}

}  // namespace pegaso::vision
