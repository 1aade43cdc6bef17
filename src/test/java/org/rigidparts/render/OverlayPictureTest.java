package org.rigidparts.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import javax.xml.parsers.DocumentBuilderFactory;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.Joint;
import org.rigidparts.core.Part;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.Segmentation;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;

class OverlayPictureTest {
    /**
     * Two 50-point bars joined at (60, 40); in pose 2 the second has turned
     * 90 degrees about the joint, but the result leaves it where it was, so
     * that part 2 explains few of its points and the result is unreliable.
     */
    private static Segmentation hingeWithAWrongMotion() {
        double[] x1 = new double[100], y1 = new double[100], x2 = new double[100], y2 = new double[100];
        int[] labels = new int[100];
        for (int i = 0; i < 50; i++) {
            x1[i] = x2[i] = 10 + i;
            y1[i] = y2[i] = 40;
            x1[50 + i] = 60 + i;
            y1[50 + i] = 40;
            x2[50 + i] = 60;
            y2[50 + i] = 40 + i;
            labels[i] = 1;
            labels[50 + i] = 2;
        }
        List<Part> parts = Arrays.asList(new Part(1, 50, 50, RigidTransform.IDENTITY, 0),
                new Part(2, 50, 50, RigidTransform.IDENTITY, 0));
        return new Segmentation("linear", new PointSet(x1, y1), new PointSet(x2, y2), labels, labels, parts,
                Collections.singletonList(new Joint(1, 1, 2, 60, 40, 60, 40)), 1, 20,
                Collections.<String, Double>emptyMap(), Double.NaN);
    }

    /** The SVG is the PNG's drawing: its size, every part's points in its colour, the numbers, boxes and legend. */
    @Test
    void theSvgFigureHoldsWhatThePngShows() throws Exception {
        Segmentation s = hingeWithAWrongMotion();
        BufferedImage png = OverlayPicture.draw(s, 200, 120);
        Document svg = DocumentBuilderFactory.newInstance().newDocumentBuilder()
                .parse(new ByteArrayInputStream(OverlayPicture.svg(s, 200, 120).getBytes(StandardCharsets.UTF_8)));
        Element root = svg.getDocumentElement();
        assertEquals("svg", root.getTagName());
        assertEquals(String.valueOf(png.getWidth()), root.getAttribute("width"));
        assertEquals(String.valueOf(png.getHeight()), root.getAttribute("height"));

        PartColours colours = PartColours.of(s);
        String one = String.format("#%06x", colours.rgb(1)), two = String.format("#%06x", colours.rgb(2));
        // per pose, each part's points are one path of 50 squares; then each legend swatch
        assertEquals(3, count(svg, "path", "fill", one));
        assertEquals(3, count(svg, "path", "fill", two));
        assertEquals(50 + 50 + 1, squares(svg, one));
        // part 2 explains too few in both poses: a dashed box each; part 1 none
        assertEquals(2, count(svg, "rect", "stroke", two));
        assertEquals(0, count(svg, "rect", "stroke", one));
        assertEquals(4, count(svg, "circle", "fill", "none")); // a joint's two rings per pose

        List<String> texts = new ArrayList<>();
        NodeList t = svg.getElementsByTagName("text");
        for (int i = 0; i < t.getLength(); i++) {
            texts.add(t.item(i).getTextContent());
        }
        assertEquals(2, Collections.frequency(texts, "1"));
        assertEquals(2, Collections.frequency(texts, "J1"));
        assertTrue(texts.contains("unreliable, check the result"), texts.toString());
        assertTrue(s.confidence().part(2) < 0.1);
        assertTrue(texts.contains(String.format("2: 0.0\u00b0, %.0f%%", 100 * s.confidence().part(2))),
                texts.toString());
        assertTrue(texts.contains("1: 0.0\u00b0, 100%"), texts.toString());

        // the SVG's squares sit on pixels of their colour in the PNG, but for those that numbers and rings cover
        int squares = 0, same = 0;
        NodeList paths = svg.getElementsByTagName("path");
        for (int i = 0; i < paths.getLength(); i++) {
            Element e = (Element) paths.item(i);
            int rgb = Integer.parseInt(e.getAttribute("fill").substring(1), 16);
            for (String square : e.getAttribute("d").split("z")) {
                String[] corner = square.substring(1, square.indexOf('h')).split(" ");
                int x = (int) Math.round(Double.parseDouble(corner[0])) + 1;
                int y = (int) Math.round(Double.parseDouble(corner[1])) + 1;
                squares++;
                same += rgb == (png.getRGB(x, y) & 0xFFFFFF) ? 1 : 0;
            }
        }
        assertTrue(same >= 0.85 * squares, same + " of " + squares);
    }

    private static int count(Document d, String tag, String attribute, String value) {
        NodeList n = d.getElementsByTagName(tag);
        int c = 0;
        for (int i = 0; i < n.getLength(); i++) {
            c += value.equals(((Element) n.item(i)).getAttribute(attribute)) ? 1 : 0;
        }
        return c;
    }

    /** How many squares ("M ... z") the paths of one colour draw. */
    private static int squares(Document d, String fill) {
        NodeList n = d.getElementsByTagName("path");
        int c = 0;
        for (int i = 0; i < n.getLength(); i++) {
            Element e = (Element) n.item(i);
            if (fill.equals(e.getAttribute("fill"))) {
                c += e.getAttribute("d").split("z", -1).length - 1;
            }
        }
        return c;
    }
}
