#include "tptdg/render/report_check.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <unordered_map>

#include "report_util.hpp"
#include "tptdg/error.hpp"

namespace tptdg::render {
namespace {

namespace fs = std::filesystem;

constexpr const char* k_result_id = "tptdg-check-result";

// Injected as the first element of <head>, so it runs before any script of the page and before a
// Content-Security-Policy <meta> (which would otherwise forbid it). After the load event it
// probes every image, SVG image, video and poster, then writes its findings as ASCII-only JSON
// into a hidden <pre>, which --dump-dom prints.
constexpr const char* k_check_script = R"js(
(function () {
  'use strict';
  var errors = [], logged = [], raw = [];
  function text(args) { return Array.prototype.map.call(args, String).join(' '); }
  // `said` is the text Chromium logs for the same event, so the C++ side does not count it twice.
  function record(kind, message, said) { raw.push(String(said === undefined ? message : said)); errors.push(kind + ': ' + message); }
  var original = {};
  ['error', 'log', 'info', 'debug', 'warn'].forEach(function (level) {
    original[level] = console[level];
    console[level] = function () {
      if (level === 'error') record('console.error', text(arguments)); else logged.push(text(arguments));
      return original[level].apply(console, arguments);
    };
  });
  window.addEventListener('error', function (e) {
    var t = e.target;
    if (t && t !== window && t.tagName) {
      record('resource', '<' + t.tagName.toLowerCase() + '> failed to load ' +
             String(t.currentSrc || t.src || t.getAttribute('href') || '').slice(0, 80));
    } else {
      record('script', e.message + ' (line ' + e.lineno + ')', e.message);
    }
  }, true);
  window.addEventListener('unhandledrejection', function (e) { record('promise', String(e.reason)); });
  document.addEventListener('securitypolicyviolation', function (e) {
    record('csp', 'blocked by the Content-Security-Policy (' + e.violatedDirective + '): ' +
           String(e.blockedURI).slice(0, 80));
  });
  var timeout = __TIMEOUT__;
  function label(el, url) {
    return el.getAttribute('alt') || el.getAttribute('aria-label') || el.id ||
           String(url || '').slice(0, 40);
  }
  function probe_image(kind, el, url) {
    return new Promise(function (resolve) {
      var done = false;
      function finish(ok, detail) { if (!done) { done = true; resolve({kind: kind, label: label(el, url), loaded: ok, detail: detail}); } }
      var img = kind === 'img' ? el : new Image();
      function check() {
        if (img.complete && img.naturalWidth > 0) finish(true, img.naturalWidth + 'x' + img.naturalHeight);
        else finish(false, 'not decoded (naturalWidth ' + img.naturalWidth + ')');
      }
      if (kind !== 'img') img.src = url;
      if (!url) { finish(false, 'no URL'); return; }
      img.decode().then(check, check);
      setTimeout(function () { finish(false, 'not loaded after ' + timeout + ' ms'); }, timeout);
    });
  }
  function probe_video(v) {
    return new Promise(function (resolve) {
      var done = false;
      function finish(ok, detail) { if (!done) { done = true; resolve({kind: 'video', label: label(v, v.currentSrc), loaded: ok, detail: detail}); } }
      function state() { return 'readyState ' + v.readyState + ', ' + v.videoWidth + 'x' + v.videoHeight; }
      function failed() { finish(false, 'error ' + (v.error ? v.error.code : 'no playable source') + ', ' + state()); }
      if (v.readyState >= 1) { finish(v.videoWidth > 0, state()); return; }
      v.addEventListener('loadedmetadata', function () { finish(v.videoWidth > 0, state()); });
      v.addEventListener('error', failed);
      Array.prototype.forEach.call(v.querySelectorAll('source'), function (s) { s.addEventListener('error', failed); });
      if (v.networkState === 3) failed();
      setTimeout(function () { finish(false, 'no metadata after ' + timeout + ' ms, ' + state()); }, timeout);
    });
  }
  window.addEventListener('load', function () {
    var probes = [];
    Array.prototype.forEach.call(document.querySelectorAll('img'), function (img) {
      probes.push(probe_image('img', img, img.currentSrc || img.src));
    });
    Array.prototype.forEach.call(document.querySelectorAll('svg image'), function (el) {
      var url = el.getAttribute('href') || el.getAttributeNS('http://www.w3.org/1999/xlink', 'href');
      probes.push(probe_image('svg image', el, url));
    });
    Array.prototype.forEach.call(document.querySelectorAll('video'), function (v) {
      probes.push(probe_video(v));
      if (v.getAttribute('poster')) probes.push(probe_image('poster', v, v.getAttribute('poster')));
    });
    Promise.all(probes).then(function (elements) {
      var external = performance.getEntriesByType('resource').map(function (r) { return r.name; })
          .filter(function (n) { return n.indexOf('data:') !== 0; });
      external.forEach(function (n) { record('request', 'the page requested ' + n.slice(0, 80)); });
      var json = JSON.stringify({elements: elements, errors: errors, raw: raw, logged: logged})
          .replace(/[<>&\u007f-\uffff]/g, function (c) { return '\\u' + ('000' + c.charCodeAt(0).toString(16)).slice(-4); });
      var pre = document.createElement('pre');
      pre.id = '__RESULT_ID__';
      pre.hidden = true;
      pre.textContent = json;
      document.documentElement.appendChild(pre);
    });
  });
})();
)js";

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// Where the injected script goes: right after <head ...>, else after <html ...>, else first.
std::size_t injection_point(const std::string& html) {
  std::string lower(html.size(), ' ');
  std::transform(html.begin(), html.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* tag : {"<head", "<html"}) {
    for (std::size_t at = lower.find(tag); at != std::string::npos; at = lower.find(tag, at + 1)) {
      const char next = at + std::strlen(tag) < lower.size() ? lower[at + std::strlen(tag)] : '\0';
      if (next != '>' && next != ' ' && next != '\t' && next != '\n' && next != '\r') continue;
      const std::size_t close = lower.find('>', at);
      if (close != std::string::npos) return close + 1;
    }
  }
  // After a doctype, if any, so the page stays in standards mode.
  if (lower.rfind("<!doctype", 0) == 0) {
    const std::size_t close = lower.find('>');
    if (close != std::string::npos) return close + 1;
  }
  return 0;
}

// The console messages in Chromium's --enable-logging=stderr log, which look like
//   [pid:tid:date:INFO:CONSOLE:12] "message", source: file:///... (12)
std::vector<std::string> console_messages(const std::string& log) {
  std::vector<std::string> messages;
  std::size_t pos = 0;
  while (pos < log.size()) {
    std::size_t end = log.find('\n', pos);
    if (end == std::string::npos) end = log.size();
    const std::string line = log.substr(pos, end - pos);
    pos = end + 1;
    const std::size_t marker = line.find(":CONSOLE");
    if (marker == std::string::npos) continue;
    const std::size_t open = line.find("] \"", marker);
    const std::size_t close = line.rfind("\", source: ");
    if (open == std::string::npos || close == std::string::npos || close < open + 3) {
      messages.push_back(line.substr(marker + 1));
    } else {
      messages.push_back(line.substr(open + 3, close - open - 3));
    }
  }
  return messages;
}

std::string html_unescape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  static const std::pair<const char*, char> k_entities[] = {
      {"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&#39;", '\''}};
  for (std::size_t i = 0; i < text.size();) {
    bool matched = false;
    if (text[i] == '&') {
      for (const auto& [entity, c] : k_entities) {
        if (text.compare(i, std::strlen(entity), entity) == 0) {
          out += c;
          i += std::strlen(entity);
          matched = true;
          break;
        }
      }
    }
    if (!matched) out += text[i++];
  }
  return out;
}

}  // namespace

bool BrowserCheck::ok() const {
  return completed && errors.empty() &&
         std::all_of(elements.begin(), elements.end(), [](const auto& e) { return e.loaded; });
}

std::string BrowserCheck::summary() const {
  if (!completed) {
    return "the checking script did not finish (the page's load event never came, or a probe "
           "hung); " + (errors.empty() ? std::string("no error recorded") : errors.front());
  }
  std::map<std::string, int> loaded, failed;
  std::string first_failure;
  for (const auto& e : elements) {
    (e.loaded ? loaded : failed)[e.kind]++;
    if (!e.loaded && first_failure.empty()) {
      first_failure = e.kind + " '" + e.label + "' did not load (" + e.detail + ")";
    }
  }
  std::string counts;
  for (const auto& [kind, n] : loaded) counts += (counts.empty() ? "" : ", ") + std::to_string(n) + " " + kind;
  std::string line = (counts.empty() ? "nothing" : counts) + " loaded";
  if (!failed.empty()) {
    int n = 0;
    for (const auto& [kind, count] : failed) n += count;
    line += "; " + std::to_string(n) + " failed, first: " + first_failure;
  }
  if (errors.empty()) {
    line += "; no errors";
  } else {
    line += "; " + std::to_string(errors.size()) + " error(s), first: " + errors.front();
  }
  return line;
}

BrowserCheck check_page_in_browser(const std::string& html_path, const BrowserCheckOptions& options) {
  std::string html = detail::read_whole_file(html_path);
  std::string script = replace_all(k_check_script, "__TIMEOUT__", std::to_string(options.media_timeout_ms));
  script = replace_all(script, "__RESULT_ID__", k_result_id);
  html.insert(injection_point(html), "<script>" + script + "</script>");

  detail::TempDir scratch("tptdg-check-");
  const std::string page = scratch.path() + "/check.html";
  detail::write_whole_file(page, html);

  // The probes give up after media_timeout_ms of virtual time; the budget leaves room past that.
  const int budget = std::max(options.chromium.virtual_time_budget_ms, options.media_timeout_ms + 2000);
  std::vector<std::string> args{
      "--enable-logging=stderr", "--v=0",
      "--virtual-time-budget=" + std::to_string(budget),
      "--window-size=" + std::to_string(options.window_width) + "," +
          std::to_string(options.window_height),
      "--run-all-compositor-stages-before-draw", "--dump-dom"};
  std::string screenshot;
  if (!options.screenshot_path.empty()) {
    screenshot = scratch.path() + "/screenshot.png";
    args.push_back("--screenshot=" + screenshot);
  }
  args.push_back(detail::file_url(page));
  const ChromiumRun run = run_chromium(args, options.chromium);

  BrowserCheck check;
  check.seconds = run.seconds;
  check.console = console_messages(run.err);
  std::set<std::string> explained;
  const std::string open = std::string("<pre id=\"") + k_result_id + "\" hidden=\"\">";
  const std::size_t start = run.out.find(open);
  const std::size_t stop = start == std::string::npos ? start : run.out.find("</pre>", start);
  if (start != std::string::npos && stop != std::string::npos) {
    const std::string json_text = html_unescape(run.out.substr(start + open.size(), stop - start - open.size()));
    const nlohmann::json result = nlohmann::json::parse(json_text, nullptr, false);
    if (!result.is_discarded()) {
      check.completed = true;
      for (const auto& e : result.value("elements", nlohmann::json::array())) {
        check.elements.push_back({e.value("kind", ""), e.value("label", ""), e.value("loaded", false),
                                  e.value("detail", "")});
      }
      for (const auto& e : result.value("errors", nlohmann::json::array())) check.errors.push_back(e.get<std::string>());
      for (const auto& e : result.value("raw", nlohmann::json::array())) explained.insert(e.get<std::string>());
      for (const auto& e : result.value("logged", nlohmann::json::array())) explained.insert(e.get<std::string>());
    }
  }
  // Chromium logs console messages without their level. One that the script saw as a plain log
  // call is fine; one it already recorded as an error is not counted twice; anything else comes
  // from the browser itself (a blocked resource, an uncaught error before the script ran).
  for (const auto& message : check.console) {
    if (explained.count(message) == 0) check.errors.push_back("console: " + message);
  }
  if (!screenshot.empty()) {
    std::error_code ec;
    if (!fs::is_regular_file(screenshot, ec)) {
      throw ChromiumFailure("Chromium wrote no screenshot of '" + html_path + "'");
    }
    fs::copy_file(screenshot, options.screenshot_path, fs::copy_options::overwrite_existing, ec);
    if (ec) {
      throw Error("cannot write the screenshot '" + options.screenshot_path + "': " + ec.message() +
                  "; choose another path");
    }
    check.screenshot_path = options.screenshot_path;
  }
  return check;
}

double ink_fraction(const Image& image) {
  if (image.pixels.empty()) return 0.0;
  std::unordered_map<std::uint32_t, std::size_t> counts;
  for (const std::uint32_t p : image.pixels) ++counts[p];
  std::size_t most = 0;
  for (const auto& [colour, n] : counts) most = std::max(most, n);
  return 1.0 - static_cast<double>(most) / static_cast<double>(image.pixels.size());
}

}  // namespace tptdg::render
