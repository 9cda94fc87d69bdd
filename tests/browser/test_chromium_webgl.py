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
