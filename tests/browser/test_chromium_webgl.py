"""The headless Chromium the browser tests use can render WebGL at all."""

from browser_support import PageErrors, element_pixels, image_is_nonblank


def test_headless_chromium_has_webgl2_and_draws_pixels(browser):
    page = browser.new_page()
    errors = PageErrors(page)
    page.set_content(
        """<canvas id=c width=120 height=80></canvas><script>
        const gl = document.getElementById('c').getContext('webgl2');
        window.hasGL = !!gl;
        if (gl) {
          gl.enable(gl.SCISSOR_TEST);
          [[0, 0, 1, 0, 0], [40, 0, 0, 1, 0], [80, 0, 0, 0, 1]].forEach(([x, y, r, g, b]) => {
            gl.scissor(x, y, 40, 80); gl.clearColor(r, g, b, 1); gl.clear(gl.COLOR_BUFFER_BIT);
          });
        }
        </script>"""
    )
    assert page.evaluate("window.hasGL"), "getContext('webgl2') returned null: no WebGL in headless Chromium"
    img = element_pixels(page.locator("#c"))
    assert img.shape[:2] == (80, 120)
    # Left third red, middle green, right blue, exactly as drawn.
    assert tuple(img[40, 20, :3]) == (255, 0, 0)
    assert tuple(img[40, 60, :3]) == (0, 255, 0)
    assert tuple(img[40, 100, :3]) == (0, 0, 255)
    assert image_is_nonblank(img)
    assert not errors.page_errors, errors.report()
    page.close()


def test_a_flat_canvas_counts_as_blank_and_a_small_change_as_a_change(browser):
    # The JupyterLab test's "rendered" and "slider changed the picture" checks, on known pixels.
    from browser_support import images_differ

    page = browser.new_page()
    page.set_content(
        """<canvas id=c width=100 height=60></canvas><script>
        const gl = document.getElementById('c').getContext('webgl2');
        gl.clearColor(1, 1, 1, 1); gl.clear(gl.COLOR_BUFFER_BIT);
        window.square = (x) => { gl.enable(gl.SCISSOR_TEST); gl.scissor(x, 20, 10, 10);
          gl.clearColor(0.8, 0.1, 0.1, 1); gl.clear(gl.COLOR_BUFFER_BIT); gl.disable(gl.SCISSOR_TEST); };
        </script>"""
    )
    canvas = page.locator("#c")
    flat = element_pixels(canvas)
    assert not image_is_nonblank(flat)
    page.evaluate("window.square(10)")
    one = element_pixels(canvas)
    assert images_differ(flat, one)
    assert not images_differ(one, element_pixels(canvas))  # unchanged picture: no change reported
    page.close()
