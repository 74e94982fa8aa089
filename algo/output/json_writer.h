// A small, deterministic JSON writer (keys in insertion order, fixed number formatting).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace ql {

class JsonWriter {
public:
  JsonWriter& beginObject(const std::string& key = "");
  JsonWriter& endObject();
  JsonWriter& beginArray(const std::string& key = "");
  JsonWriter& endArray();
  JsonWriter& value(const std::string& key, const std::string& v);
  JsonWriter& value(const std::string& key, const char* v) { return value(key, std::string(v)); }
  JsonWriter& value(const std::string& key, int64_t v);
  JsonWriter& value(const std::string& key, int v) { return value(key, int64_t(v)); }
  JsonWriter& value(const std::string& key, bool v);
  JsonWriter& value(const std::string& key, double v, int decimals); // fixed decimals
  JsonWriter& milli(const std::string& key, int64_t thousandths);    // exact decimal of a fixed-point value
  JsonWriter& raw(const std::string& key, const std::string& json);  // an already formatted JSON value
  const std::string& str() const { return out_; }

  static std::string quote(const std::string& s);
  static std::string milliText(int64_t thousandths); // "12", "12.5", "-0.125"

private:
  void prefix(const std::string& key);
  std::string out_;
  std::vector<bool> first_; // per open container: nothing written yet
};

} // namespace ql
