format: pipetool/scene-1
name: room_0065
cell: 0.1
room: [5.6, 8.4, 3.5]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.5]
- kind: column
  min: [0.0, 7.7, 0.0]
  max: [0.7, 8.4, 3.5]
- kind: column
  min: [0.0, 4.3, 0.0]
  max: [0.7, 5.0, 3.5]
- kind: column
  min: [4.9, 0.0, 0.0]
  max: [5.6, 0.7, 3.5]
- kind: column
  min: [4.9, 7.7, 0.0]
  max: [5.6, 8.4, 3.5]
- kind: column
  min: [4.9, 4.3, 0.0]
  max: [5.6, 5.0, 3.5]
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [5.6, 0.3, 3.5]
  role: main
- kind: beam
  min: [0.0, 8.1, 2.8]
  max: [5.6, 8.4, 3.5]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [0.3, 8.4, 3.5]
  role: main
- kind: beam
  min: [5.3, 0.0, 2.8]
  max: [5.6, 8.4, 3.5]
  role: main
- kind: beam
  min: [0.0, 4.5, 2.8]
  max: [5.6, 4.8, 3.5]
  role: main
- kind: beam
  min: [2.3, 0.0, 3.1]
  max: [2.5, 8.4, 3.5]
  role: secondary
pipes:
- id: p1
  start: [5.6, 6.45, 0.95]
  end: [4.65, 8.4, 2.55]
  diameter: 0.1
