"""graspscope serve in headless Chromium: the first picture equals `render` of the page's saved
view, real mouse clicks inspect a point and a grasp, a grasp annotated in the page lands in the
sidecar (and a stale second tab gets a conflict, never overwriting), the keyboard switches
frames without touching the mouse first."""
import json
import pytest
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.keys import Keys

from serve_browser import (Server, browser, open_page, page_view, render_of, stage_screenshot,
                           synthetic_dataset, wait, wait_rest, within_golden)


@pytest.fixture(scope="module")
def dataset():
    return synthetic_dataset("serve_browser")


@pytest.fixture(scope="module")
def served(dataset):
    ds, grasps = dataset
    with Server(ds, "--grasps", grasps) as s:
        s.inputs = [ds, "--grasps", grasps]
        yield s


def click_canvas(driver, pixel):
    canvas = driver.find_element("id", "scene")
    size = canvas.size
    # W3C offsets are from the element's centre.
    ActionChains(driver).move_to_element_with_offset(
        canvas, int(pixel[0] - size["width"] / 2), int(pixel[1] - size["height"] / 2)).click().perform()


def test_first_picture_equals_render_of_its_saved_view(page, served, tmp_path):
    shot = stage_screenshot(page, tmp_path / "page.png")
    reference = render_of(page_view(page), served.inputs, tmp_path / "render.png")
    share = within_golden(shot, reference)
    print(f"first picture: {share:.4f} of the pixels within 2/255 of render --view")
    assert share >= 0.98, f"only {share:.4f} of the pixels within 2/255 of render --view"
    stats = page.execute_script("return window.graspscope.stats")
    assert stats["firstPictureMs"] < 10000


def test_an_orbit_by_real_mouse_drag_still_equals_render(page, served, tmp_path):
    canvas = page.find_element("id", "scene")
    ActionChains(page).move_to_element(canvas).click_and_hold().move_by_offset(120, 0) \
        .move_by_offset(120, 40).release().perform()
    wait_rest(page)
    view = json.loads(page_view(page))
    assert abs(view["eye"][0]) + abs(view["eye"][1]) + abs(view["eye"][2]) > 1e-3, "the camera did not move"
    shot = stage_screenshot(page, tmp_path / "page.png")
    reference = render_of(json.dumps(view), served.inputs, tmp_path / "render.png")
    share = within_golden(shot, reference)
    print(f"after an orbit: {share:.4f} of the pixels within 2/255 of render --view")
    # Off the sensor's pixel grid, 1-pixel point sprites land on pixel edges everywhere, and
    # SwiftShader and llvmpipe snap such positions differently: the holes of a dense cloud fall
    # on other pixels (2.2 % of them here, the grippers and colours equal). The first picture
    # is held to 98 %; this one to 97 %, so a real drift (a wrong matrix, colour or size) fails.
    assert share >= 0.97, f"only {share:.4f} of the pixels within 2/255 of render --view"


def find_pixel(driver, kind):
    """A canvas pixel where a click inspects `kind` ("grasp" or "point" on an object)."""
    centres = driver.execute_script("""
        const t = window.graspscope, g = t.picture.grippers;
        const out = [];
        for (let i = 0; i < g.count; ++i) out.push(t.projectToPixel([g.instances[16*i+9], g.instances[16*i+10], g.instances[16*i+11]]));
        return out;""")
    offsets = [(0, 0), (0, 6), (6, 0), (0, -6), (-6, 0), (0, 12), (12, 0), (0, -12), (-12, 0)]
    for c in centres:
        for dx, dy in offsets:
            p = [c[0] + dx, c[1] + dy]
            hit = driver.execute_script("return window.graspscope.pickAt(arguments[0])", p)
            if hit and kind in hit:
                return p, hit
    raise AssertionError(f"no pixel inspects a {kind}")


def test_clicking_a_point_shows_its_views_and_a_gripper_its_verdicts(page):
    pixel, hit = find_pixel(page, "point")
    click_canvas(page, pixel)
    wait(page, "return !document.getElementById('seed-view').hidden", what="the seed inspector")
    seed = page.find_element("id", "seed-view").text
    assert f"point {hit['point']}" in seed
    # The point's values, as the window's hover shows them (every field of the cloud).
    fields = page.find_element("id", "point-fields").text
    assert "label" in fields and "height" in fields, fields
    assert "view" in seed
    # The landscape is there when a label point is within reach, else the note says why.
    assert page.find_elements("css selector", "#seed-view canvas.landscape") or "label point" in seed or "no" in seed
    pixel, hit = find_pixel(page, "grasp")
    click_canvas(page, pixel)
    wait(page, "return !document.getElementById('grasp-view').hidden", what="the grasp inspector")
    text = page.find_element("id", "grasp-view").text
    assert f"grasp row {hit['grasp']}" in text
    assert "collision" in text.lower() or "detector" in text.lower() or ":" in text


def test_a_grasp_annotated_in_the_page_lands_in_the_sidecar(page, served):
    pixel, hit = find_pixel(page, "grasp")
    click_canvas(page, pixel)
    wait(page, "return !document.getElementById('grasp-view').hidden", what="the grasp inspector")
    page.find_element("id", "annotation-note").send_keys("from the browser")
    page.find_element("id", "annotate-bad").click()
    wait(page, "return document.getElementById('status').textContent.includes('saved')", what="saved")
    sidecar = page.execute_script("return window.graspscope.picture.annotations.sidecar")
    text = open(sidecar).read()
    assert "from the browser" in text
    doc = json.loads(text)
    assert "bad" in json.dumps(doc)

    # A second tab read the annotations; the first writes again; the second's edit is refused.
    second = browser()
    try:
        open_page(second, served)
        # The second tab looks at the grasp (it sees the first tab's "bad"), then the first tab
        # changes it, then the second, stale, tab writes its own verdict.
        second.execute_async_script("""
            const done = arguments[arguments.length - 1], t = window.graspscope;
            fetch('/api/inspect', {method: 'POST', body: JSON.stringify({display: t.display, frame: t.frame,
              view: t.view, grasp: arguments[0]})}).then(r => r.json()).then(a => { t.seen = a.grasp.annotation; done(); });""",
            hit["grasp"])
        assert second.execute_script("return window.graspscope.seen.verdict") == "bad"
        page.find_element("id", "annotate-good").click()
        wait(page, "return document.getElementById('status').textContent.includes('good (saved)')", what="saved")
        second.execute_async_script("""
            const done = arguments[arguments.length - 1], t = window.graspscope;
            fetch('/api/annotate', {method: 'POST', body: JSON.stringify({display: t.display, frame: t.frame,
              view: t.view, grasp: arguments[0], verdict: 'bad', note: 'stale tab', seen: t.seen,
              revision: t.picture.annotations.revision})}).then(r => r.text()).then(text => { t.lastReply = text; done(); });""",
            hit["grasp"])
        reply = json.loads(second.execute_script("return window.graspscope.lastReply"))
        assert "another tab" in reply["error"]
        assert reply["annotation"]["verdict"] == "good"  # what is there now, for the stale tab
        text = open(sidecar).read()
        assert "stale tab" not in text
        assert '"good"' in text
    finally:
        second.quit()


def test_the_keyboard_switches_frames_without_the_mouse(page):
    before = page.execute_script("return window.graspscope.picture.generation")
    ActionChains(page).send_keys("n").perform()
    wait(page, "return window.graspscope.picture.model.frame === 1", what="frame 1")
    wait_rest(page)
    assert page.execute_script("return window.graspscope.picture.generation") != before
    assert page.find_element("id", "frame-number").get_attribute("value") == "1"
    ActionChains(page).send_keys("p").perform()
    wait(page, "return window.graspscope.picture.model.frame === 0", what="frame 0")
    # Past the last frame: refused with a message, the frame stays.
    ActionChains(page).send_keys("p").perform()
    wait(page, "return document.getElementById('status').textContent.includes('outside')", what="refusal")
    assert page.execute_script("return window.graspscope.picture.model.frame") == 0


def sidecar_text(driver):
    with open(driver.execute_script("return window.graspscope.picture.annotations.sidecar")) as f:
        return f.read()


def test_the_brush_paints_labels_into_the_sidecar_and_ctrl_z_takes_them_back(page):
    ActionChains(page).send_keys("1").perform()  # label 1 and the brush on, from the keyboard
    wait(page, "return window.graspscope.painting === true", what="the brush")
    canvas = page.find_element("id", "scene")
    ActionChains(page).move_to_element_with_offset(canvas, -60, 40).click_and_hold() \
        .move_by_offset(40, 0).move_by_offset(40, 0).move_by_offset(40, 0).release().perform()
    wait(page, "return document.getElementById('status').textContent.includes('painted')", what="painted")
    painted = sidecar_text(page)
    assert '"runs"' in painted
    status = page.find_element("id", "status").text
    assert int(status.split()[1]) > 0, status
    ActionChains(page).key_down(Keys.CONTROL).send_keys("z").key_up(Keys.CONTROL).perform()
    wait(page, "return !document.getElementById('status').textContent.includes('painted')", what="undo")
    wait(page, "return window.graspscope.busy === 0", what="the answer")
    assert sidecar_text(page) != painted


def test_a_link_opens_its_frame_and_grasp(served, page):
    row = page.execute_script("return window.graspscope.picture.grippers.rows[5]")
    linked = browser()
    try:
        linked.get(served.url + "#frame=1&camera=kinect")
        wait(linked, "return window.graspscope.ready", what="the first picture")
        assert linked.execute_script("return window.graspscope.picture.model.frame") == 1
        # The token left the address bar (the cookie keeps the page authorised).
        assert "token" not in linked.current_url
        linked.get(served.url + f"#frame=0&grasp={row}")
        wait(linked, "return !document.getElementById('grasp-view').hidden", what="the grasp inspector")
        assert f"grasp row {row}" in linked.find_element("id", "grasp-view").text
        linked.get(served.url + "#scene=7&frame=0")
        wait(linked, "return document.getElementById('status').textContent.includes('scene 7')", what="the notice")
    finally:
        linked.quit()
