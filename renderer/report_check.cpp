#include "tptdg/render/report_check.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "report_devtools.hpp"
#include "report_util.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/report_html.hpp"

namespace tptdg::render {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Runs in every new document before any of its own scripts (DevTools injects it, so the page's
// Content-Security-Policy does not apply). It records resources that fail and CSP violations as
// they happen, and defines window.__tptdgProbe(timeout_ms), which the check calls after the load
// event: a promise of every image, SVG image, video and poster's state. Console messages and
// uncaught exceptions come from DevTools events, with their level, not from here.
constexpr const char* k_check_script = R"js(
(function () {
  'use strict';
  var errors = [];
  window.addEventListener('error', function (e) {
    var t = e.target;
    if (t && t !== window && t.tagName) {
      errors.push('resource: <' + t.tagName.toLowerCase() + '> failed to load ' +
                  String(t.currentSrc || t.src || t.getAttribute('href') || '').slice(0, 80));
    }
  }, true);
  document.addEventListener('securitypolicyviolation', function (e) {
    errors.push('csp: blocked by the Content-Security-Policy (' + e.violatedDirective + '): ' +
                String(e.blockedURI).slice(0, 80));
  });
  function label(el, url) {
    return el.getAttribute('alt') || el.getAttribute('aria-label') || el.id ||
           String(url || '').slice(0, 40);
  }
  function once(resolve) {
    var done = false;
    return function (value) { if (!done) { done = true; resolve(value); } };
  }
  function probeImage(kind, el, url, timeout) {
    return new Promise(function (resolve) {
      var finish = once(function (r) { resolve({kind: kind, label: label(el, url), loaded: r[0], detail: r[1]}); });
      if (!url) { finish([false, 'no URL']); return; }
      var img = kind === 'img' ? el : new Image();
      function check() {
        if (img.complete && img.naturalWidth > 0) finish([true, img.naturalWidth + 'x' + img.naturalHeight]);
        else finish([false, 'not decodable (naturalWidth ' + img.naturalWidth + ')']);
      }
      if (kind !== 'img') img.src = url;
      img.decode().then(check, check);
      setTimeout(function () { finish([false, 'not loaded after ' + timeout + ' ms']); }, timeout);
    });
  }
  function probeVideo(v, timeout) {
    return new Promise(function (resolve) {
      var finish = once(function (r) { resolve({kind: 'video', label: label(v, v.currentSrc), loaded: r[0], detail: r[1]}); });
      function state() { return 'readyState ' + v.readyState + ', ' + v.videoWidth + 'x' + v.videoHeight; }
      function failed() { finish([false, 'error ' + (v.error ? v.error.code : 'no playable source') + ', ' + state()]); }
      function ready() { finish([v.videoWidth > 0, state()]); }
      if (v.readyState >= 1) { ready(); return; }
      v.addEventListener('loadedmetadata', ready);
      v.addEventListener('error', failed);
      Array.prototype.forEach.call(v.querySelectorAll('source'), function (s) { s.addEventListener('error', failed); });
      if (v.networkState === 3) failed();
      if (v.preload === 'none') v.load();
      setTimeout(function () { finish([false, 'no metadata after ' + timeout + ' ms, ' + state()]); }, timeout);
    });
  }
  window.__tptdgProbe = function (timeout) {
    var probes = [];
    Array.prototype.forEach.call(document.querySelectorAll('img'), function (img) {
      probes.push(probeImage('img', img, img.currentSrc || img.src, timeout));
    });
    Array.prototype.forEach.call(document.querySelectorAll('svg image'), function (el) {
      var url = el.getAttribute('href') || el.getAttributeNS('http://www.w3.org/1999/xlink', 'href');
      probes.push(probeImage('svg image', el, url, timeout));
    });
    Array.prototype.forEach.call(document.querySelectorAll('video'), function (v) {
      probes.push(probeVideo(v, timeout));
      if (v.getAttribute('poster')) probes.push(probeImage('poster', v, v.getAttribute('poster'), timeout));
    });
    return Promise.all(probes).then(function (elements) { return {elements: elements, errors: errors}; });
  };
})();
)js";

// The text of a console call's arguments, as DevTools describes them.
std::string console_text(const json& args) {
  std::string text;
  for (const auto& a : args) {
    std::string part;
    if (a.contains("value")) {
      part = a["value"].is_string() ? a["value"].get<std::string>() : a["value"].dump();
    } else if (a.contains("unserializableValue")) {
      part = a["unserializableValue"].get<std::string>();
    } else {
      part = a.value("description", a.value("type", "?"));
    }
    text += (text.empty() ? "" : " ") + part;
  }
  return text;
}

std::string first_line(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

}  // namespace

bool BrowserCheck::ok() const {
  return completed && errors.empty() &&
         std::all_of(elements.begin(), elements.end(), [](const auto& e) { return e.loaded; });
}

std::string BrowserCheck::summary() const {
  if (!completed) {
    return "the check did not complete: " +
           (errors.empty() ? std::string("no error recorded") : errors.front());
  }
  std::map<std::string, int> loaded;
  int failed = 0;
  std::string first_failure;
  for (const auto& e : elements) {
    if (e.loaded) {
      ++loaded[e.kind];
    } else if (failed++ == 0) {
      first_failure = e.kind + " '" + e.label + "' did not load (" + e.detail + ")";
    }
  }
  std::string counts;
  for (const auto& [kind, n] : loaded)
    counts += (counts.empty() ? "" : ", ") + std::to_string(n) + " " + kind;
  std::string line = (counts.empty() ? "nothing" : counts) + " loaded";
  if (failed > 0) line += "; " + std::to_string(failed) + " failed, first: " + first_failure;
  if (errors.empty()) {
    line += "; no errors";
  } else {
    line += "; " + std::to_string(errors.size()) + " error(s), first: " + errors.front();
  }
  return line;
}

BrowserCheck check_page_in_browser(const std::string& html_path,
                                   const BrowserCheckOptions& options) {
  std::error_code ec;
  if (!fs::is_regular_file(html_path, ec)) {
    throw Error("cannot check '" + html_path + "': no such file; write the report first");
  }
  if (options.window_width < 1 || options.window_height < 1 || options.window_width > 16384 ||
      options.window_height > 16384) {
    throw Error("browser check window " + std::to_string(options.window_width) + "x" +
                std::to_string(options.window_height) +
                " is out of range; use 1 to 16384 pixels a side");
  }
  const std::string url = detail::file_url(html_path);
  detail::DevToolsSession session(options.chromium,
                                  {"--window-size=" + std::to_string(options.window_width) + "," +
                                   std::to_string(options.window_height)});
  for (const char* domain : {"Page.enable", "Runtime.enable", "Log.enable", "Network.enable"})
    session.call(domain);
  session.call("Emulation.setDeviceMetricsOverride", {{"width", options.window_width},
                                                      {"height", options.window_height},
                                                      {"deviceScaleFactor", 1},
                                                      {"mobile", false}});
  session.call("Page.addScriptToEvaluateOnNewDocument", {{"source", k_check_script}});
  const json navigation = session.call("Page.navigate", {{"url", url}});
  if (navigation.contains("errorText")) {
    throw ChromiumFailure("Chromium could not open '" + html_path +
                          "': " + navigation["errorText"].get<std::string>());
  }
  session.wait_for_event("Page.loadEventFired");

  BrowserCheck check;
  const json evaluated = session.call(
      "Runtime.evaluate",
      {{"expression", "window.__tptdgProbe(" + std::to_string(options.media_timeout_ms) + ")"},
       {"awaitPromise", true},
       {"returnByValue", true}});
  if (evaluated.contains("exceptionDetails")) {
    const json& details = evaluated["exceptionDetails"];
    check.errors.push_back(
        "the checking script failed: " +
        first_line(details.contains("exception")
                       ? details["exception"].value("description", details.value("text", "?"))
                       : details.value("text", "?")));
  } else {
    const json value = evaluated.value("result", json::object()).value("value", json::object());
    check.completed = value.contains("elements");
    for (const auto& e : value.value("elements", json::array())) {
      check.elements.push_back({e.value("kind", ""), e.value("label", ""), e.value("loaded", false),
                                e.value("detail", "")});
    }
    for (const auto& e : value.value("errors", json::array()))
      check.errors.push_back(e.get<std::string>());
  }

  if (!options.screenshot_path.empty()) {
    const json shot =
        session.call("Page.captureScreenshot", {{"format", "png"}, {"fromSurface", true}});
    const std::string png = base64_decode(shot.value("data", ""));
    try {
      detail::write_whole_file(options.screenshot_path, png);
    } catch (const Error&) {
      throw Error("cannot write the screenshot '" + options.screenshot_path +
                  "'; choose another path");
    }
    check.screenshot_path = options.screenshot_path;
  }
  session.close();
  check.seconds = session.seconds();

  for (const json& event : session.events()) {
    const std::string method = event.value("method", "");
    const json params = event.value("params", json::object());
    if (method == "Runtime.consoleAPICalled") {
      const std::string type = params.value("type", "log");
      const std::string text = console_text(params.value("args", json::array()));
      check.console.push_back(type + ": " + text);
      if (type == "error" || type == "assert")
        check.errors.push_back("console." + type + ": " + text);
    } else if (method == "Runtime.exceptionThrown") {
      const json details = params.value("exceptionDetails", json::object());
      const std::string text =
          details.contains("exception")
              ? details["exception"].value("description", details.value("text", "?"))
              : details.value("text", "?");
      check.console.push_back("exception: " + first_line(text));
      check.errors.push_back("script: " + first_line(text) + " (line " +
                             std::to_string(details.value("lineNumber", -1) + 1) + ")");
    } else if (method == "Log.entryAdded") {
      const json entry = params.value("entry", json::object());
      const std::string level = entry.value("level", "info");
      const std::string text = entry.value("text", "");
      check.console.push_back(level + ": " + text);
      if (level == "error") check.errors.push_back("console: " + text);
    } else if (method == "Network.requestWillBeSent") {
      const std::string request = params.value("request", json::object()).value("url", "");
      if (request.rfind("data:", 0) != 0 && request != url && request != "about:blank") {
        check.errors.push_back("request: the page requested " + request.substr(0, 80));
      }
    }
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
