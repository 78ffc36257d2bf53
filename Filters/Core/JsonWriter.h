// A minimal JSON emitter for the reports of the CLI and the Python binding: objects, arrays of
// numbers or of objects, strings, null.
#ifndef JsonWriter_h
#define JsonWriter_h

#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

namespace aoc
{

class JsonWriter
{
public:
  JsonWriter& BeginObject() { return this->Open('{'); }
  JsonWriter& EndObject() { return this->Close(this->First.size() == 1 ? "\n}" : "}"); }
  /// A list of objects (lists of numbers are Value(std::vector)).
  JsonWriter& BeginArray() { return this->Open('['); }
  JsonWriter& EndArray() { return this->Close("]"); }
  JsonWriter& Key(const std::string& key)
  {
    this->Separate();
    this->Output += this->First.size() == 1 ? "\n  " : (this->Output.back() == ',' ? " " : "");
    this->Quote(key);
    this->Output += ": ";
    this->AfterKey = true;
    return *this;
  }
  JsonWriter& Value(const std::string& text)
  {
    this->Separate();
    this->Quote(text);
    return *this;
  }
  JsonWriter& Value(const char* text) { return this->Value(std::string(text)); }
  JsonWriter& Value(bool flag)
  {
    this->Separate();
    this->Output += flag ? "true" : "false";
    return *this;
  }
  JsonWriter& Value(double number)
  {
    this->Separate();
    if (!std::isfinite(number))
    {
      this->Output += "null";
      return *this;
    }
    char text[32];
    std::snprintf(text, sizeof(text), "%.17g", number);
    this->Output += text;
    return *this;
  }
  template<typename Integer, typename = std::enable_if_t<std::is_integral<Integer>::value>>
  JsonWriter& Value(Integer number)
  {
    this->Separate();
    this->Output += std::to_string(number);
    return *this;
  }
  template<typename Number>
  JsonWriter& Value(const std::vector<Number>& numbers)
  {
    this->Separate();
    this->Output += '[';
    for (std::size_t i = 0; i < numbers.size(); ++i)
    {
      this->Output += i ? ", " : "";
      this->AfterKey = true;
      this->Value(numbers[i]);
    }
    this->Output += ']';
    return *this;
  }
  JsonWriter& Null()
  {
    this->Separate();
    this->Output += "null";
    return *this;
  }
  const std::string& Text() const { return this->Output; }

private:
  std::string Output;
  std::vector<bool> First;
  bool AfterKey = false;

  JsonWriter& Open(char bracket)
  {
    this->Separate();
    this->Output += bracket;
    this->First.push_back(true);
    return *this;
  }
  JsonWriter& Close(const char* bracket)
  {
    this->First.pop_back();
    this->Output += bracket;
    return *this;
  }

  // Commas go between members; a value right after its key needs none.
  void Separate()
  {
    if (this->AfterKey)
    {
      this->AfterKey = false;
      return;
    }
    if (!this->First.empty())
    {
      if (!this->First.back())
      {
        this->Output += ',';
      }
      this->First.back() = false;
    }
  }
  void Quote(const std::string& text)
  {
    this->Output += '"';
    for (char c : text)
    {
      switch (c)
      {
        case '"':
          this->Output += "\\\"";
          break;
        case '\\':
          this->Output += "\\\\";
          break;
        case '\n':
          this->Output += "\\n";
          break;
        case '\t':
          this->Output += "\\t";
          break;
        default:
          if (static_cast<unsigned char>(c) < 0x20)
          {
            char escaped[8];
            std::snprintf(escaped, sizeof(escaped), "\\u%04x", c);
            this->Output += escaped;
          }
          else
          {
            this->Output += c;
          }
      }
    }
    this->Output += '"';
  }
};

} // namespace aoc

#endif
