#include "ui/PortalFileChooser.h"

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <vector>

#include <dbus/dbus.h>

namespace momask::ui {
namespace {

constexpr const char* kPortalName = "org.freedesktop.portal.Desktop";
constexpr const char* kPortalPath = "/org/freedesktop/portal/desktop";
constexpr const char* kChooserInterface = "org.freedesktop.portal.FileChooser";
constexpr const char* kRequestInterface = "org.freedesktop.portal.Request";
constexpr int kCallTimeoutMs = 20000;   // the first call may start xdg-desktop-portal

std::atomic<unsigned> g_tokens{0};

// One {key: variant} entry of an a{sv} dictionary; `value` appends the variant's content.
void appendOption(DBusMessageIter* dict, const char* key, const char* signature, const std::function<void(DBusMessageIter*)>& value) {
    DBusMessageIter entry, variant;
    dbus_message_iter_open_container(dict, DBUS_TYPE_DICT_ENTRY, nullptr, &entry);
    dbus_message_iter_append_basic(&entry, DBUS_TYPE_STRING, &key);
    dbus_message_iter_open_container(&entry, DBUS_TYPE_VARIANT, signature, &variant);
    value(&variant);
    dbus_message_iter_close_container(&entry, &variant);
    dbus_message_iter_close_container(dict, &entry);
}

void appendString(DBusMessageIter* it, const std::string& s) {
    const char* text = s.c_str();
    dbus_message_iter_append_basic(it, DBUS_TYPE_STRING, &text);
}

// A filter as the portal takes it: (name, [(0, glob), ...]); globs in lower and upper case.
void appendFilter(DBusMessageIter* it, const FileFilter& f) {
    DBusMessageIter filter, globs;
    dbus_message_iter_open_container(it, DBUS_TYPE_STRUCT, nullptr, &filter);
    appendString(&filter, f.name);
    dbus_message_iter_open_container(&filter, DBUS_TYPE_ARRAY, "(us)", &globs);
    std::vector<std::string> patterns;
    for (const std::string& ext : f.extensions) {
        patterns.push_back("*" + ext);
        std::string upper = ext;
        for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        if (upper != ext) patterns.push_back("*" + upper);
    }
    if (patterns.empty()) patterns.push_back("*");
    for (const std::string& p : patterns) {
        DBusMessageIter glob;
        const dbus_uint32_t kind = 0;   // 0: a glob pattern, 1: a MIME type
        dbus_message_iter_open_container(&globs, DBUS_TYPE_STRUCT, nullptr, &glob);
        dbus_message_iter_append_basic(&glob, DBUS_TYPE_UINT32, &kind);
        appendString(&glob, p);
        dbus_message_iter_close_container(&globs, &glob);
    }
    dbus_message_iter_close_container(&filter, &globs);
    dbus_message_iter_close_container(it, &filter);
}

void appendBytes(DBusMessageIter* it, const std::string& s) {   // "ay", NUL-terminated as the portal expects
    DBusMessageIter bytes;
    dbus_message_iter_open_container(it, DBUS_TYPE_ARRAY, "y", &bytes);
    const char* data = s.c_str();
    dbus_message_iter_append_fixed_array(&bytes, DBUS_TYPE_BYTE, &data, static_cast<int>(s.size() + 1));
    dbus_message_iter_close_container(it, &bytes);
}

DBusMessage* chooserCall(const FileDialogRequest& r, const std::string& token) {
    const bool save = r.mode == FileDialogMode::Save;
    DBusMessage* call = dbus_message_new_method_call(kPortalName, kPortalPath, kChooserInterface, save ? "SaveFile" : "OpenFile");
    DBusMessageIter args, options;
    dbus_message_iter_init_append(call, &args);
    appendString(&args, "");   // parent window: none that the portal can use under GLFW
    appendString(&args, r.title.empty() ? std::string(save ? "Save" : "Open") : r.title);
    dbus_message_iter_open_container(&args, DBUS_TYPE_ARRAY, "{sv}", &options);
    appendOption(&options, "handle_token", "s", [&](DBusMessageIter* v) { appendString(v, token); });
    appendOption(&options, "modal", "b", [](DBusMessageIter* v) {
        const dbus_bool_t yes = TRUE;
        dbus_message_iter_append_basic(v, DBUS_TYPE_BOOLEAN, &yes);
    });
    if (!r.filters.empty()) {
        appendOption(&options, "filters", "a(sa(us))", [&](DBusMessageIter* v) {
            DBusMessageIter list;
            dbus_message_iter_open_container(v, DBUS_TYPE_ARRAY, "(sa(us))", &list);
            for (const FileFilter& f : r.filters) appendFilter(&list, f);
            dbus_message_iter_close_container(v, &list);
        });
        appendOption(&options, "current_filter", "(sa(us))", [&](DBusMessageIter* v) { appendFilter(v, r.filters.front()); });
    }
    std::error_code error;
    const std::string folder = (r.folder.empty() ? std::filesystem::current_path(error) : r.folder).string();
    if (!folder.empty()) appendOption(&options, "current_folder", "ay", [&](DBusMessageIter* v) { appendBytes(v, folder); });
    if (save && !r.fileName.empty()) appendOption(&options, "current_name", "s", [&](DBusMessageIter* v) { appendString(v, r.fileName); });
    dbus_message_iter_close_container(&args, &options);
    return call;
}

// The first of the Response's "uris" (u response, a{sv} results); empty when there is none.
std::string firstUri(DBusMessage* response) {
    DBusMessageIter it, dict;
    if (!dbus_message_iter_init(response, &it) || !dbus_message_iter_next(&it) || dbus_message_iter_get_arg_type(&it) != DBUS_TYPE_ARRAY)
        return {};
    for (dbus_message_iter_recurse(&it, &dict); dbus_message_iter_get_arg_type(&dict) == DBUS_TYPE_DICT_ENTRY; dbus_message_iter_next(&dict)) {
        DBusMessageIter entry, variant, uris;
        dbus_message_iter_recurse(&dict, &entry);
        const char* key = nullptr;
        dbus_message_iter_get_basic(&entry, &key);
        if (std::string(key) != "uris" || !dbus_message_iter_next(&entry)) continue;
        dbus_message_iter_recurse(&entry, &variant);
        if (dbus_message_iter_get_arg_type(&variant) != DBUS_TYPE_ARRAY) return {};
        dbus_message_iter_recurse(&variant, &uris);
        if (dbus_message_iter_get_arg_type(&uris) != DBUS_TYPE_STRING) return {};
        const char* uri = nullptr;
        dbus_message_iter_get_basic(&uris, &uri);
        return uri;
    }
    return {};
}

std::string requestPath(DBusConnection* c, const std::string& token) {
    std::string sender = dbus_bus_get_unique_name(c) + 1;   // ":1.42" -> "1_42"
    for (char& ch : sender)
        if (ch == '.') ch = '_';
    return std::string(kPortalPath) + "/request/" + sender + "/" + token;
}

}  // namespace

bool PortalFileChooser::sessionBusConfigured() {
    const char* address = std::getenv("DBUS_SESSION_BUS_ADDRESS");
    if (address && *address) return true;
    const char* runtime = std::getenv("XDG_RUNTIME_DIR");
    std::error_code error;
    return runtime && *runtime && std::filesystem::exists(std::filesystem::path(runtime) / "bus", error);
}

std::string PortalFileChooser::pathOfUri(const std::string& uri) {
    const std::string scheme = "file://";
    if (uri.rfind(scheme, 0) != 0) return {};
    std::string rest = uri.substr(scheme.size());
    if (rest.rfind("localhost/", 0) == 0) rest = rest.substr(9);
    if (rest.empty() || rest[0] != '/') return {};
    std::string path;
    for (size_t i = 0; i < rest.size(); ++i) {
        if (rest[i] == '%' && i + 2 < rest.size() && std::isxdigit(static_cast<unsigned char>(rest[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(rest[i + 2]))) {
            path += static_cast<char>(std::stoi(rest.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            path += rest[i];
        }
    }
    return path;
}

PortalFileChooser::PortalFileChooser(FileDialogRequest request, std::function<void()> wake)
    : wake_(std::move(wake)), worker_([this, r = std::move(request)] { run(r); }) {}

PortalFileChooser::~PortalFileChooser() {
    stop_ = true;
    worker_.join();
}

FileDialogAnswer PortalFileChooser::poll() {
    std::lock_guard<std::mutex> lock(mutex_);
    return answer_;
}

void PortalFileChooser::answer(FileDialogAnswer a) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        answer_ = std::move(a);
    }
    if (wake_) wake_();
}

void PortalFileChooser::run(const FileDialogRequest& request) {
    using Status = FileDialogAnswer::Status;
    if (!sessionBusConfigured()) return answer({Status::Unavailable, {}, "no D-Bus session bus"});
    DBusError error;
    dbus_error_init(&error);
    DBusConnection* c = dbus_bus_get_private(DBUS_BUS_SESSION, &error);
    if (!c) {
        answer({Status::Unavailable, {}, std::string("D-Bus session bus: ") + error.message});
        dbus_error_free(&error);
        return;
    }
    dbus_connection_set_exit_on_disconnect(c, FALSE);
    const std::string token = "momask" + std::to_string(++g_tokens);
    std::string handle = requestPath(c, token);
    const std::string rule = std::string("type='signal',interface='") + kRequestInterface + "',member='Response'";
    dbus_bus_add_match(c, rule.c_str(), &error);   // before the call: the answer may come at once
    dbus_error_free(&error);

    DBusMessage* call = chooserCall(request, token);
    DBusMessage* reply = dbus_connection_send_with_reply_and_block(c, call, kCallTimeoutMs, &error);
    dbus_message_unref(call);
    if (!reply) {
        answer({Status::Unavailable, {}, std::string("desktop portal: ") + (error.message ? error.message : "no reply")});
        dbus_error_free(&error);
    } else {
        const char* path = nullptr;
        if (dbus_message_get_args(reply, &error, DBUS_TYPE_OBJECT_PATH, &path, DBUS_TYPE_INVALID)) handle = path;   // older portals pick their own
        dbus_error_free(&error);
        dbus_message_unref(reply);
        bool answered = false;
        while (!answered && !stop_ && dbus_connection_read_write(c, 100)) {
            while (DBusMessage* m = dbus_connection_pop_message(c)) {
                if (!answered && dbus_message_is_signal(m, kRequestInterface, "Response") && dbus_message_get_path(m) && handle == dbus_message_get_path(m)) {
                    answered = true;
                    dbus_uint32_t code = 2;
                    DBusMessageIter it;
                    if (dbus_message_iter_init(m, &it) && dbus_message_iter_get_arg_type(&it) == DBUS_TYPE_UINT32) dbus_message_iter_get_basic(&it, &code);
                    const std::string file = code == 0 ? pathOfUri(firstUri(m)) : std::string();
                    if (code == 0 && !file.empty()) answer({Status::Chosen, file, {}});
                    else if (code == 1 || code == 0) answer({Status::Cancelled, {}, {}});
                    else answer({Status::Unavailable, {}, "the desktop portal's chooser ended without an answer"});
                }
                dbus_message_unref(m);
            }
        }
        if (!answered && stop_) {   // the app closed the dialog: ask the portal to take it down
            DBusMessage* close = dbus_message_new_method_call(kPortalName, handle.c_str(), kRequestInterface, "Close");
            dbus_connection_send(c, close, nullptr);
            dbus_connection_flush(c);
            dbus_message_unref(close);
        } else if (!answered) {
            answer({Status::Unavailable, {}, "the D-Bus connection closed"});
        }
    }
    dbus_connection_close(c);
    dbus_connection_unref(c);
}

}  // namespace momask::ui
