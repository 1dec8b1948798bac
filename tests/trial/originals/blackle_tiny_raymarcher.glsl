//CC0 1.0 Universal https://creativecommons.org/publicdomain/zero/1.0/
//To the extent possible under law, Blackle Mori has waived all copyright and related or neighboring rights to this work.

//a shader is a program that is executed for each pixel on the screen.
//there is no communication between pixels, all the shader knows about
//are the current pixel coordinate, and some global variables which are
//the same for each pixel (for example, the time.)

//in the purest sense, you can imagine a shader as just a function that
//takes in a pixel coordinate and outputs its colour. that's all it does.

//in this example, we will make a simple raymarcher to render a sphere!

//here is the main function for the shader. it takes in the current pixel
//coordinate, "fragCoord", and outputs the colour that this pixel should
//be, "fragColor". other functions can be defined, but they must be called
//from this mainImage function in order to do anything.
void mainImage( out vec4 fragColor, in vec2 fragCoord )
{
    //in order to make our raytracer, we must map the pixel coordinates
    //to the range (-1, 1). this will make it easier to generate our
    //camera. the following code sets uv to be the mapped coordinates
    vec2 uv = (fragCoord-iResolution.xy*0.5)/iResolution.y;

    //next, we have to define the camera. to understand how we do this,
    //I'd like to first explain what 3d vectors actually mean in a shader.
    //a 3d vector has the type 'vec3'. you may have noticed there are vec2
    //and vec4s already referenced in this code. as you might imagine,
    //these are 2d vectors and 4d vectors respectively.
    
    //a vec3 can represent anything. they can be used to define a point in
    //3d space, an RGB colour, or even the direction an object is pointing.
    //it is up to us to choose how we want to use these vectors.
    
    //so, how do we define a camera? the first thing we want to know is where
    //in space the camera is positioned. we can use a vec3 for this, and use
    //it to define the 3d coordinates of the camera. I like to call this
    //vector 'init', because it is the initial point.
    vec3 init = vec3(-4, 0, 0);
    //why I placed our camera at this location will become clear later!
    
    //next we need to know what direction our camera is pointing. if you've
    //ever looked inside a digital camera, you might know that there is a 
    //sensor with many light sensing pixels arranged in a grid. light
    //from the outside enters though the camera lens, and depending on the
    //direction it entered from, a particular pixel will receive that light.
    
    //to do 3d graphics, we can try to simulate how this camera works. we
    //identify each pixel our our screen with a pixel on a virtual camera's
    //sensor, then "trace" the path that light would have taken to reach that
    //pixel. the direction light takes is defined by a vec3 whose length is 1.
    
    //to calculate this direction, we use the following piece of code:
    vec3 cam = normalize(vec3(1, uv));
    //you might be wondering, "I thought vec3 takes three values?" well yes,
    //since uv is a vec2, then the vec3 type will take the two components from
    //the vec2 and use them for the y and z coordinates. together with the "1"
    //which is the x coordinate, that makes three components.
    
    //the normalize function divides the input vector by that vector's length,
    //this gives us a vector of length 1, which we are using to define the
    //camera's direction.
    
    //so, where is the camera pointing? the y and z coordinates define the
    //location of a pixel on the the virtual camera's sensor, and the x coordinate
    //defines the location of the focal point of the camera. by drawing a line
    //from the origin to vec3(1, uv), we get the direction that light needs to
    //travel to hit that pixel on the virtual sensor.
    
    //the camera is pointing along the x axis, in the positive direction. since
    //we're starting at vec3(-4, 0, 0), this implies we are looking toward the
    //origin. this is where we are going to place a sphere!
    
    //but how do we define a sphere? how do we define the scene we are looking at?
    //we will use is a construct called a "signed distance function." this is a
    //function that takes a point in 3d space, and returns the shortest distance
    //to the surface of the scene. let's write some code to explain how you can
    //use such a function to do 3d graphics!
    
    //first thing we must do is define a point in 3d space which we will update
    //inside a loop. this loop will make this point get closer and closer to the
    //surface of the scene at every iteration. the initial value of this point will
    //be the 'init' point for the camera.
    vec3 p = init;
    //this point will move along the camera ray as it gets closer and closer
    //to the surface. and once it hits the surface, we can use its location to
    //pick a suitable output colour. so far so good.
    
    //but what if the point never reaches the surface? what colour do we choose
    //then? and worse, how can we tell if this has happened or not? well, we
    //use a boolean for that. it will be true if the point actually hit something
    //in our scene.
    bool hit = false;
    
    //next, we define the bounds of this loop. the longer you make the loop,
    //the more accurate the rendering will be. don't make this value too big,
    //or your graphics card might hang! I like to use 100 iterations
    for (int i = 0; i < 100; i++) {
        //now we have reached the meat of this excersize. the first thing we
        //must do is figure out how close the point is to the surface using
        //our distance function. but I haven't defined it yet, so here is where
        //we decide what to render.
        
        //I want to render a sphere. the signed distance function for a sphere
        //at the origin is one of the simplest functions. you take the distance of
        //the point to the origin, and subtract the radius. if the point is
        //inside the sphere, the resulting distance will be negative. this is where
        //the "signed" part of signed distance functions come in. I want a sphere
        //of radius 1, so I will subtract 1.
        float dist = distance(p, vec3(0.)) - 1.;
        //this can also be written as length(p)-1, to save even more characters!
        
        //next, we need to determine if we're "close enough" to the surface. to do
        //this we just compare distance to some small value. this "small value"
        //is often referred to as "epsilon", which is a tradition from mathematics.
        //I like to use 0.001 as my epsilon value.
        if (abs(dist) < 0.001) {
            //since we are close enough, we need to set our 'hit' value to true,
            //and exit the loop prematurely.
            hit = true;
            break;
        }
        
        //if we're not close enough, we need to figure out how to move our point
        //closer. we have two constraints that we also have to deal with. the
        //point cannot stray from the camera ray, if it does then the result will be
        //completely meaningless. another problem is since we know the closest distance
        //to the surface, we cannot move the point further than that distance in any
        //direction, otherwise we may have jumped into the surface, or worse, jumped over
        //some small object in our scene!
        
        //what we'll do is use both of these constraints as strengths. since we cannot
        //stray from the line defined by cam, let's just move along this line by some
        //distance. and since we know the scene is no less than dist units away, we can
        //safely jump along the line by that value and be confident that we haven't missed
        //any part of our scene.
        p += dist*cam;
        //and that's it for the body of the loop!
    }
    
    //at the end of the loop, either hit is false meaning the point didn't reach the
    //surface, or hit is true and p is the closest point on the surface to the camera.
    //what I like to do when I write a shader is use the coordinates of the point as
    //the RGB colour. however we have a problem, since p can be any coordinate in 3d
    //space, but an RGB colour must be between 0 and 1. to get around this, I pass the
    //point into sin, then normalize sin between 0 and 1. this tends to give a quick
    //visual of the scene, and more complicated shading can come later.
    
    //for some reason, fragColor has four components. The first three coordinates are the
    //red, green and blue channels. the fourth is unused by shadertoy, but I believe it is
    //meant to be the alpha channel in general. we can set the rgb components individually
    //and leave the last component unset.
    
    //I am going to use the ternary operator, which is `a ? b : c`. this means 'if a
    //is true, then use the value b, otherwise use c.'
    fragColor.rgb = hit ? sin(p)*0.5+0.5 : vec3(0.25);
    //the vec3(0.25) defines the background colour. this makes the colour around the sphere
    //a dark grey, which I think looks very pretty :3

    //and that's it! if this interests you, I recommend playing around with some of the
    //variables we chose. for example, the location of 'init'. you can move it around,
    //and maybe use the 'iTime' variable, which gives the seconds that the shader has been
    //running for, to change the position based on time. you could also change the radius
    //of our sphere, or even (if you are feeling adventurous) figure out a way to rotate
    //the camera around it.
    
    //thanks for reading!
}