format: pipetool/scene-1
name: room_0061
cell: 0.1
room: [5.3, 6.4, 3.7]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.7]
- kind: column
  min: [0.0, 5.7, 0.0]
  max: [0.7, 6.4, 3.7]
- kind: column
  min: [4.6, 0.0, 0.0]
  max: [5.3, 0.7, 3.7]
- kind: column
  min: [4.6, 5.7, 0.0]
  max: [5.3, 6.4, 3.7]
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [5.3, 0.3, 3.7]
  role: main
- kind: beam
  min: [0.0, 6.1, 3.0]
  max: [5.3, 6.4, 3.7]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [0.3, 6.4, 3.7]
  role: main
- kind: beam
  min: [5.0, 0.0, 3.0]
  max: [5.3, 6.4, 3.7]
  role: main
- kind: beam
  min: [2.8, 0.0, 3.3]
  max: [3.0, 6.4, 3.7]
  role: secondary
pipes:
- id: p1
  start: [3.65, 6.4, 1.65]
  end: [0.0, 2.65, 2.95]
  diameter: 0.1
