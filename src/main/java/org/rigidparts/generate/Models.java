package org.rigidparts.generate;

/** The articulated objects of the test data. */
public final class Models {
    private Models() {
    }

    /**
     * A wooden artist's mannequin like the thesis's (4.2.2): torso, head, upper
     * arms, forearms with hands, thighs, shins with feet, joined by ball-joint
     * discs. The torso's x axis points to the head. Ten parts, nine joints.
     */
    public static ArticulatedModel puppet() {
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("puppet");
        int torso = b.root("torso", new Ellipse(0, 0, 80, 44, 0));
        b.child("head", torso, 88, 0, 0, 11, new Ellipse(38, 0, 32, 26, 0));
        for (int side = -1; side <= 1; side += 2) {
            String s = side < 0 ? "left" : "right";
            int upper = b.child("upper arm " + s, torso, 56, side * 40, 180 - side * 28, 12,
                    new Ellipse(50, 0, 42, 14, 0));
            b.child("forearm " + s, upper, 98, 0, 0, 11,
                    new Ellipse(40, 0, 34, 12, 0), new Ellipse(88, 0, 17, 11, 0));
        }
        for (int side = -1; side <= 1; side += 2) {
            String s = side < 0 ? "left" : "right";
            int thigh = b.child("thigh " + s, torso, -66, side * 26, 180 - side * 8, 14,
                    new Ellipse(58, 0, 50, 19, 0));
            b.child("shin " + s, thigh, 116, 0, 0, 12,
                    new Ellipse(50, 0, 42, 15, 0), new Ellipse(100, side * 10, 12, 22, 0));
        }
        return b.build();
    }

    /** A chain of {@code n} ellipses end to end, like the objects of thesis Table 3.1. */
    public static ArticulatedModel chain(int n) {
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("chain" + n);
        int prev = b.root("link 1", new Ellipse(0, 0, 70, 26, 0));
        double jx = 80;
        for (int i = 2; i <= n; i++) {
            prev = b.child("link " + i, prev, jx, 0, 0, 14, new Ellipse(72, 0, 62, 22, 0));
            b.limits(prev, -150, 150); // a link may fold back onto the one before
            jx = 146;
        }
        return b.build();
    }

    /**
     * A desk lamp: a heavy base, two arms and a shade. Not human, a chain of
     * four parts of very different shapes.
     */
    public static ArticulatedModel lamp() {
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("lamp");
        int base = b.root("base", new Ellipse(0, 0, 70, 16, 0), new Ellipse(0, -22, 16, 14, 0));
        int lower = b.child("lower arm", base, 0, -42, -90, 12, new Ellipse(70, 0, 62, 9, 0));
        int upper = b.child("upper arm", lower, 138, 0, 60, 11, new Ellipse(62, 0, 54, 8, 0));
        b.child("shade", upper, 126, 0, 50, 12, new Ellipse(44, 0, 40, 28, 0), new Ellipse(20, 0, 16, 34, 0));
        return b.build();
    }

    /**
     * A star: an oval body with five limbs of different lengths at irregular
     * angles, so that no turn of the body maps the star onto itself. Six
     * parts, five joints, all on the body.
     */
    public static ArticulatedModel star() {
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("star");
        int body = b.root("body", new Ellipse(0, 0, 52, 40, 0));
        double[] angles = {0, 80, 150, 215, 290};
        double[] lengths = {44, 54, 36, 58, 46};
        for (int k = 0; k < angles.length; k++) {
            double a = StrictMath.toRadians(angles[k]);
            double rx = 48 * StrictMath.cos(a), ry = 36 * StrictMath.sin(a);
            b.child("limb " + (k + 1), body, rx, ry, angles[k], 12, new Ellipse(lengths[k], 0, lengths[k] - 4, 12, 0));
        }
        return b.build();
    }

    /**
     * Scissors: two blades with handles that cross at one pivot, so the parts
     * overlap in the image around the joint. The second blade opens by its
     * joint angle plus 25 degrees; its limits keep the scissors between almost
     * shut and wide open.
     */
    public static ArticulatedModel scissors() {
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("scissors");
        b.root("blade 1", new Ellipse(46, 0, 80, 8, 0), new Ellipse(-62, 0, 26, 15, 0));
        int second = b.child("blade 2", 0, 0, 0, 25, 7, new Ellipse(46, 0, 80, 8, 0),
                new Ellipse(-62, 0, 26, 15, 0));
        b.limits(second, -13, 75);
        return b.build();
    }

    /**
     * A four-legged animal seen from the side: body, head, and four legs of
     * two segments each (upper leg, lower leg with a hoof). Ten parts.
     */
    public static ArticulatedModel animal() {
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("animal");
        int body = b.root("body", new Ellipse(0, 0, 100, 36, 0));
        int head = b.child("head", body, 96, -22, -35, 12, new Ellipse(34, 0, 32, 18, 0));
        b.limits(head, -50, 50);
        double[] hips = {70, 34, -44, -80};
        for (int k = 0; k < hips.length; k++) {
            int upper = b.child("upper leg " + (k + 1), body, hips[k], 26, 90, 12, new Ellipse(30, 0, 30, 11, 0));
            b.child("lower leg " + (k + 1), upper, 62, 0, 0, 10, new Ellipse(28, 0, 28, 8, 0),
                    new Ellipse(56, 4, 8, 10, 0));
        }
        return b.build();
    }
}
