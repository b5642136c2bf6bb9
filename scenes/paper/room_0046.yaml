format: pipetool/scene-1
name: room_0046
cell: 0.1
room: [7.8, 6.6, 3.4]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.4]
- kind: column
  min: [0.0, 6.2, 0.0]
  max: [0.4, 6.6, 3.4]
- kind: column
  min: [7.4, 0.0, 0.0]
  max: [7.8, 0.4, 3.4]
- kind: column
  min: [7.4, 6.2, 0.0]
  max: [7.8, 6.6, 3.4]
- kind: column
  min: [3.4, 0.0, 0.0]
  max: [3.8, 0.4, 3.4]
- kind: column
  min: [3.4, 6.2, 0.0]
  max: [3.8, 6.6, 3.4]
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [7.8, 0.4, 3.4]
  role: main
- kind: beam
  min: [0.0, 6.2, 2.8]
  max: [7.8, 6.6, 3.4]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [0.4, 6.6, 3.4]
  role: main
- kind: beam
  min: [7.4, 0.0, 2.8]
  max: [7.8, 6.6, 3.4]
  role: main
- kind: beam
  min: [3.4, 0.0, 2.8]
  max: [3.8, 6.6, 3.4]
  role: main
- kind: beam
  min: [3.2, 0.0, 3.0]
  max: [3.4, 6.6, 3.4]
  role: secondary
- kind: beam
  min: [5.6, 0.0, 3.0]
  max: [5.8, 6.6, 3.4]
  role: secondary
pipes:
- id: p1
  start: [3.25, 6.6, 1.25]
  end: [1.35, 0.0, 0.35]
  diameter: 0.1
