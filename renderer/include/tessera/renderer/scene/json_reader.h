// Reading scene JSON with errors a user can act on: syntax errors carry file:line:column,
// type errors and unknown keys carry the JSON path ("materials.floor.base_color") and, for
// unknown keys, a "did you mean" suggestion.
#pragma once

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace tessera {

// Parses JSON text; on a syntax error throws InputError "<file>:<line>:<column>: <message>".
nlohmann::json parseJsonText(const std::string& text, const std::string& fileName);
// Throws InputError "<file>:<line>:<column>: duplicate key 'k' (first at <line>:<column>)" for
// an object key given twice in `text`, which must be valid JSON (parseJsonText checks it).
void rejectDuplicateKeys(const std::string& text, const std::string& fileName);
// Reads and parses a file; a missing file, a directory or an over-long path is an InputError
// naming it.
nlohmann::json parseJsonFile(const std::string& path);

// A JSON path as messages show it: whole up to 200 bytes, else its start and its end around
// the length ("materials.m.layers[0].mask.multiply ... (120015 bytes) ... multiply.bias").
std::string pathForMessage(const std::string& path);

// Levenshtein distance, for "did you mean" suggestions.
int editDistance(const std::string& a, const std::string& b);
// The closest candidate within a small edit distance, or empty.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

// A view of one JSON object at a path. Every key read (or asked about) is remembered, so that
// finish() can report unknown keys with a suggestion from the known ones.
class JsonObject {
 public:
  JsonObject(const nlohmann::json& value, std::string path, std::string fileName);

  const std::string& path() const { return path_; }
  std::string childPath(const std::string& key) const;
  bool has(const std::string& key);
  const nlohmann::json& raw(const std::string& key);  // required key

  std::string getString(const std::string& key, const std::string& fallback);
  std::string requireString(const std::string& key);
  double getNumber(const std::string& key, double fallback);
  // A number stored as a float: out of float range is an error (never an infinity).
  float getFloat(const std::string& key, float fallback);
  int getInt(const std::string& key, int fallback);
  bool getBool(const std::string& key, bool fallback);
  glm::vec3 getVec3(const std::string& key, const glm::vec3& fallback);
  glm::vec3 requireVec3(const std::string& key);
  std::vector<double> getNumbers(const std::string& key, std::size_t count);
  JsonObject getObject(const std::string& key);  // required, must be an object
  // A string that must be one of `allowed` (an unknown value is an error listing them, with a
  // "did you mean" suggestion).
  std::string getChoice(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& allowed);
  // Throws for keys present in the object that were never read.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  void remember(const std::string& key);
  const nlohmann::json* find(const std::string& key);

  const nlohmann::json& value_;
  std::string path_;
  std::string fileName_;
  std::vector<std::string> known_;
};

// Validators shared by the scene parser: a finite number, a number that is finite as a float
// (|x| <= 3.4e38, checked before the conversion) and a vector of such floats.
double checkedNumber(const nlohmann::json& v, const std::string& path, const std::string& file);
float checkedFloat(const nlohmann::json& v, const std::string& path, const std::string& file);
glm::vec3 checkedVec3(const nlohmann::json& v, const std::string& path, const std::string& file);

}  // namespace tessera
