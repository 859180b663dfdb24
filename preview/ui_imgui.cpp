// The C bridge to Dear ImGui (preview/sf_ui.h). C++ only because ImGui is;
// every function forwards to one ImGui call or two.
#include "sf_ui.h"

#include "imgui.h"
#include "imgui_impl_glfw.h"
#include "imgui_impl_opengl3.h"

#include <cstdarg>
#include <cstdio>
#include <new>

struct sf_ui {
    bool windowed;
};

// The font the project already depends on for labels (fonts-dejavu-core);
// ImGui's built-in bitmap font where it is missing.
static const char *const ui_font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

extern "C" sf_ui *sf_ui_create(void *glfw_window, float scale, sf_error *err)
{
    sf_ui *ui = new (std::nothrow) sf_ui{glfw_window != nullptr};
    if (!ui)
        return sf_error_set(err, "out of memory"), nullptr;
    if (scale <= 0)
        scale = 1;
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO &io = ImGui::GetIO();
    io.IniFilename = nullptr; // the layout is the program's, not a file in the working folder
    ImGui::StyleColorsDark();
    ImGui::GetStyle().ScaleAllSizes(scale);
    if (FILE *probe = fopen(ui_font, "rb")) {
        fclose(probe);
        io.Fonts->AddFontFromFileTTF(ui_font, 15.0f * scale);
    } else {
        io.FontGlobalScale = scale;
    }
    bool ok = (!ui->windowed ||
               ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow *>(glfw_window), true)) &&
              ImGui_ImplOpenGL3_Init("#version 450");
    if (!ok) {
        if (ui->windowed)
            ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        delete ui;
        return sf_error_set(err, "Dear ImGui: the GLFW or OpenGL 3 backend did not start"),
               nullptr;
    }
    return ui;
}

extern "C" void sf_ui_destroy(sf_ui *ui)
{
    if (!ui)
        return;
    ImGui_ImplOpenGL3_Shutdown();
    if (ui->windowed)
        ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    delete ui;
}

extern "C" void sf_ui_begin_frame(sf_ui *ui, int width, int height, float seconds)
{
    ImGui_ImplOpenGL3_NewFrame();
    if (ui->windowed) {
        ImGui_ImplGlfw_NewFrame();
    } else {
        ImGuiIO &io = ImGui::GetIO();
        io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
        io.DeltaTime = seconds > 0 ? seconds : 1.0f / 60.0f;
    }
    ImGui::NewFrame();
}

extern "C" void sf_ui_render(sf_ui *)
{
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

extern "C" bool sf_ui_wants_mouse(const sf_ui *)
{
    return ImGui::GetIO().WantCaptureMouse;
}

extern "C" bool sf_ui_wants_keyboard(const sf_ui *)
{
    return ImGui::GetIO().WantCaptureKeyboard;
}

extern "C" sf_ui_input sf_ui_get_input(const sf_ui *)
{
    const ImGuiIO &io = ImGui::GetIO();
    sf_ui_input input = {};
    input.shift = io.KeyShift;
    input.control = io.KeyCtrl;
    if (io.WantCaptureMouse)
        return input;
    input.mouse_dx = io.MouseDelta.x;
    input.mouse_dy = io.MouseDelta.y;
    input.wheel = io.MouseWheel;
    input.left = io.MouseDown[ImGuiMouseButton_Left];
    input.right = io.MouseDown[ImGuiMouseButton_Right];
    input.middle = io.MouseDown[ImGuiMouseButton_Middle];
    return input;
}

extern "C" bool sf_ui_key_pressed(const sf_ui *ui, int glfw_key)
{
    // ImGui 1.86 indexes its key state by the backend's key codes.
    return ui->windowed && !ImGui::GetIO().WantCaptureKeyboard &&
           ImGui::IsKeyPressed(glfw_key, false);
}

extern "C" bool sf_ui_typed(const sf_ui *ui, unsigned character)
{
    const ImGuiIO &io = ImGui::GetIO();
    if (!ui->windowed || io.WantCaptureKeyboard)
        return false;
    for (int i = 0; i < io.InputQueueCharacters.Size; i++)
        if (io.InputQueueCharacters[i] == character)
            return true;
    return false;
}

extern "C" bool sf_ui_begin_window(const char *title, float x, float y, float width,
                                   float height, bool *open)
{
    ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_FirstUseEver);
    return ImGui::Begin(title, open);
}

extern "C" bool sf_ui_begin_sidebar(const char *title, float width, float height)
{
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_Always);
    bool shown = ImGui::Begin(title, nullptr,
                              ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                  ImGuiWindowFlags_NoCollapse);
    /* Widgets leave room for labels of about 18 characters ("specular
     * exponent"); the window's item width starts afresh at each Begin. */
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 9.5f);
    return shown;
}

extern "C" void sf_ui_end_window(void)
{
    ImGui::End();
}

extern "C" bool sf_ui_section(const char *label, bool open_at_start)
{
    return ImGui::CollapsingHeader(label, open_at_start ? ImGuiTreeNodeFlags_DefaultOpen : 0);
}

extern "C" bool sf_ui_group(const char *label)
{
    return ImGui::TreeNode(label);
}

extern "C" void sf_ui_group_end(void)
{
    ImGui::TreePop();
}

extern "C" bool sf_ui_slider_float(const char *label, float *value, float min, float max,
                                   const char *format)
{
    return ImGui::SliderFloat(label, value, min, max, format ? format : "%.3f");
}

extern "C" bool sf_ui_slider_int(const char *label, int *value, int min, int max)
{
    return ImGui::SliderInt(label, value, min, max);
}

extern "C" bool sf_ui_checkbox(const char *label, bool *value)
{
    return ImGui::Checkbox(label, value);
}

extern "C" bool sf_ui_combo(const char *label, int *index, const char *const *items, int count)
{
    return ImGui::Combo(label, index, items, count);
}

extern "C" bool sf_ui_colour(const char *label, float rgb[3])
{
    return ImGui::ColorEdit3(label, rgb, ImGuiColorEditFlags_Float);
}

extern "C" bool sf_ui_button(const char *label)
{
    return ImGui::Button(label);
}

extern "C" bool sf_ui_input_text(const char *label, char *buffer, size_t size)
{
    return ImGui::InputText(label, buffer, size);
}

extern "C" bool sf_ui_input_int2(const char *label, int values[2])
{
    return ImGui::InputInt2(label, values);
}

extern "C" void sf_ui_text(const char *format, ...)
{
    va_list args;
    va_start(args, format);
    ImGui::TextV(format, args);
    va_end(args);
}

extern "C" void sf_ui_text_wrapped(const char *format, ...)
{
    va_list args;
    va_start(args, format);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextV(format, args);
    ImGui::PopTextWrapPos();
    va_end(args);
}

extern "C" void sf_ui_text_error(const char *format, ...)
{
    va_list args;
    va_start(args, format);
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextV(format, args);
    ImGui::PopTextWrapPos();
    ImGui::PopStyleColor();
    va_end(args);
}

extern "C" void sf_ui_tooltip(const char *text)
{
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s", text);
}

extern "C" void sf_ui_same_line(void)
{
    ImGui::SameLine();
}

extern "C" void sf_ui_separator(void)
{
    ImGui::Separator();
}

extern "C" void sf_ui_push_id(int id)
{
    ImGui::PushID(id);
}

extern "C" void sf_ui_pop_id(void)
{
    ImGui::PopID();
}

extern "C" void sf_ui_graph(const char *label, const float *values, int count, int offset,
                            float max, const char *overlay)
{
    ImGui::PlotLines(label, values, count, offset, overlay, 0.0f, max,
                     ImVec2(0, 4 * ImGui::GetFrameHeight()));
}

extern "C" void sf_ui_bar(float fraction, const char *overlay)
{
    ImGui::ProgressBar(fraction, ImVec2(-1.0f, 0.0f), overlay);
}
